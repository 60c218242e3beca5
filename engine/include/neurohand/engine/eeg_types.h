// SPDX-License-Identifier: GPL-3.0-or-later
// Value types shared by every EEG producer and consumer: files, devices, DSP, models.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace neurohand::engine {

/// Row-major-by-channel matrix of samples in microvolts: rows = channels, columns = samples.
using SampleMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Something that happened at a point or over a span of a recording: a cue, a task block,
/// a decision, an exoskeleton event.
struct Event {
    double onsetSec = 0.0;    ///< from the first sample of the recording
    double durationSec = 0.0; ///< 0 for an instantaneous event
    int code = 0;             ///< numeric code as stored by the format (GDF type, BDF status…)
    std::string label;        ///< text, e.g. "T1", "FirstDigitTouch", "S  1"

    friend bool operator==(const Event&, const Event&) = default;
};

/// A whole recording held in memory (files, offline training).
struct Recording {
    std::string path;                       ///< where it came from ("" for synthetic data)
    std::string format;                     ///< "EDF+", "BDF", "GDF 2.10", "BrainVision", …
    std::vector<std::string> channelLabels; ///< one per row of `samplesUv`, as in the file
    double sampleRateHz = 0.0;              ///< common rate of every channel kept
    SampleMatrix samplesUv;                 ///< channels × samples, µV
    std::vector<Event> events;              ///< sorted by onset

    [[nodiscard]] Eigen::Index channelCount() const noexcept { return samplesUv.rows(); }
    [[nodiscard]] Eigen::Index sampleCount() const noexcept { return samplesUv.cols(); }
    [[nodiscard]] double durationSec() const noexcept {
        return sampleRateHz > 0.0 ? static_cast<double>(sampleCount()) / sampleRateHz : 0.0;
    }
};

/// A block of consecutive samples from a live source (device, simulator, replay).
/// `counter[i]` is the device's running sample counter: a jump larger than one between
/// consecutive samples (also across blocks) means dropped packets.
struct SampleBlock {
    SampleMatrix samplesUv;               ///< channels × n, µV
    std::vector<std::uint64_t> counter;   ///< n entries, monotonically increasing
    std::vector<std::int64_t> timestampNs; ///< n entries, host steady_clock when received
    std::vector<Event> events;            ///< markers inside this block (onset = seconds since start)

    [[nodiscard]] Eigen::Index sampleCount() const noexcept { return samplesUv.cols(); }
};

/// Electrode-skin contact as the headset reports it.
enum class ContactQuality : std::uint8_t { None = 0, Bad = 1, Fair = 2, Good = 3 };

} // namespace neurohand::engine
