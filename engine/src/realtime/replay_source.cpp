// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/data/reader.h>
#include <neurohand/engine/realtime/replay_source.h>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace neurohand::engine {

Result<std::unique_ptr<ReplaySource>> ReplaySource::open(const std::filesystem::path& file,
                                                         double speed, std::size_t blockSamples) {
    if (!(speed >= 0.0) || !std::isfinite(speed)) {
        return fail(ErrorCode::InvalidInput, "replay speed must be >= 0 (0 = max)");
    }
    auto recording = data::readRecording(file);
    if (!recording) {
        return std::unexpected(recording.error());
    }
    if (recording->sampleCount() == 0) {
        return fail(ErrorCode::InvalidInput, file.string() + ": no samples to replay");
    }
    return std::make_unique<ReplaySource>(std::move(*recording), speed, blockSamples);
}

Result<std::unique_ptr<EegSource>> ReplaySource::fromOptions(const SourceOptions& options) {
    const auto file = options.find("file");
    if (file == options.end() || file->second.empty()) {
        return fail(ErrorCode::InvalidInput, "replay source needs file=PATH");
    }
    double speed = 1.0;
    if (const auto it = options.find("speed"); it != options.end()) {
        if (it->second == "max") {
            speed = 0.0;
        } else {
            const auto& t = it->second;
            const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), speed);
            if (ec != std::errc() || end != t.data() + t.size() || !(speed > 0.0)) {
                return fail(ErrorCode::InvalidInput,
                            "replay option speed='" + t + "' must be a number > 0 or max");
            }
        }
    }
    std::size_t block = 0;
    if (const auto it = options.find("block"); it != options.end()) {
        const auto& t = it->second;
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), block);
        if (ec != std::errc() || end != t.data() + t.size() || block == 0) {
            return fail(ErrorCode::InvalidInput, "replay option block='" + t + "' must be > 0");
        }
    }
    auto source = open(file->second, speed, block);
    if (!source) {
        return std::unexpected(source.error());
    }
    return std::unique_ptr<EegSource>(std::move(*source));
}

ReplaySource::ReplaySource(Recording recording, double speed, std::size_t blockSamples)
    : m_recording(std::move(recording))
    , m_speed(speed) {
    m_blockSamples =
        blockSamples > 0
            ? blockSamples
            : std::max<std::size_t>(1, static_cast<std::size_t>(m_recording.sampleRateHz / 16.0));
    m_info.kind = "replay";
    m_info.name = m_recording.path;
    m_info.channelLabels = m_recording.channelLabels;
    m_info.sampleRateHz = m_recording.sampleRateHz;
    m_info.capabilities =
        m_recording.events.empty() ? SourceCapability::None : SourceCapability::GroundTruth;
}

Result<void> ReplaySource::start() {
    m_position = 0;
    m_nextEvent = 0;
    m_startTime = std::chrono::steady_clock::now();
    m_running.store(true);
    return {};
}

void ReplaySource::stop() noexcept {
    m_running.store(false);
    const std::lock_guard lock(m_wakeMutex);
    m_wake.notify_all();
}

Result<std::size_t> ReplaySource::read(SampleBlock& out, std::chrono::milliseconds timeout) {
    out.events.clear();
    if (!m_running.load()) {
        return fail(ErrorCode::DeviceNotFound, "replay of " + m_recording.path + " is stopped");
    }
    if (atEnd()) {
        return fail(ErrorCode::Io, m_recording.path + ": end of recording");
    }
    const auto total = m_recording.sampleCount();
    auto wanted = static_cast<Eigen::Index>(m_blockSamples);
    if (m_speed > 0.0) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (true) {
            const auto now = std::chrono::steady_clock::now();
            const double elapsed = std::chrono::duration<double>(now - m_startTime).count();
            const auto due = std::min<Eigen::Index>(
                total, static_cast<Eigen::Index>(elapsed * m_speed * m_recording.sampleRateHz));
            if (due - m_position >= wanted || due == total) {
                wanted = due - m_position;
                break;
            }
            if (now >= deadline) {
                wanted = due - m_position; // what has come so far (maybe nothing)
                break;
            }
            const double waitSec = static_cast<double>(m_position + wanted - due) /
                                   (m_speed * m_recording.sampleRateHz);
            std::unique_lock lock(m_wakeMutex);
            m_wake.wait_until(
                lock,
                std::min(deadline, now + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                             std::chrono::duration<double>(waitSec))),
                [this] { return !m_running.load(); });
            if (!m_running.load()) {
                return fail(ErrorCode::DeviceNotFound,
                            "replay of " + m_recording.path + " is stopped");
            }
        }
    }
    wanted = std::min(wanted, total - m_position);
    out.samplesUv = m_recording.samplesUv.middleCols(m_position, wanted);
    out.counter.resize(static_cast<std::size_t>(wanted));
    out.timestampNs.assign(static_cast<std::size_t>(wanted),
                           std::chrono::duration_cast<std::chrono::nanoseconds>(
                               std::chrono::steady_clock::now().time_since_epoch())
                               .count());
    for (Eigen::Index i = 0; i < wanted; ++i) {
        out.counter[static_cast<std::size_t>(i)] = static_cast<std::uint64_t>(m_position + i);
    }
    const double endSec = static_cast<double>(m_position + wanted) / m_recording.sampleRateHz;
    while (m_nextEvent < m_recording.events.size() &&
           m_recording.events[m_nextEvent].onsetSec < endSec) {
        out.events.push_back(m_recording.events[m_nextEvent++]);
    }
    m_position += wanted;
    return static_cast<std::size_t>(wanted);
}

} // namespace neurohand::engine
