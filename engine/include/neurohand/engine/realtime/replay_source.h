// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/eeg_source.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>

namespace neurohand::engine {

/// Plays a recording back as a live source: at `speed` × real time (1 = as recorded), or as
/// fast as it is read (speed 0 = "max"). The recording's events are delivered inside the blocks
/// that contain their onsets (ground truth). The sample counter is the sample index, so a
/// replay never shows packet loss of its own.
/// Threading as EegSource: start()/stop() control thread, read() acquisition thread.
class ReplaySource final : public EegSource {
public:
    /// Reads the file (any format data::readRecording reads). speed ≥ 0; blockSamples 0 =
    /// 1/16 s of samples per block.
    [[nodiscard]] static Result<std::unique_ptr<ReplaySource>>
    open(const std::filesystem::path& file, double speed, std::size_t blockSamples = 0);

    /// Options: file=PATH (required), speed=1|N|max, block=N.
    [[nodiscard]] static Result<std::unique_ptr<EegSource>> fromOptions(const SourceOptions& o);

    ReplaySource(Recording recording, double speed, std::size_t blockSamples);

    [[nodiscard]] Result<void> start() override;
    void stop() noexcept override;
    /// Io "end of recording" once every sample has been delivered.
    [[nodiscard]] Result<std::size_t> read(SampleBlock& out,
                                           std::chrono::milliseconds timeout) override;
    [[nodiscard]] const SourceInfo& info() const noexcept override { return m_info; }

    [[nodiscard]] bool atEnd() const noexcept { return m_position >= m_recording.sampleCount(); }
    [[nodiscard]] const Recording& recording() const noexcept { return m_recording; }

private:
    Recording m_recording;
    SourceInfo m_info;
    double m_speed = 1.0;
    std::size_t m_blockSamples = 16;
    Eigen::Index m_position = 0;
    std::size_t m_nextEvent = 0;
    std::chrono::steady_clock::time_point m_startTime;
    std::atomic<bool> m_running{false};
    std::mutex m_wakeMutex;
    std::condition_variable m_wake;
};

} // namespace neurohand::engine
