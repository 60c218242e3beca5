// SPDX-License-Identifier: GPL-3.0-or-later
// Writing recordings (sessions) with their events through BioSig.
#pragma once

#include "neurohand/engine/eeg_types.h"
#include "neurohand/engine/error.h"

#include <filesystem>

namespace neurohand::engine::data {

/// Output formats. (EDF+ is not offered: Debian's BioSig 2.5 writes EDF signals but no EDF+
/// annotations, so events would be lost.)
enum class RecordingFormat {
    Gdf2, ///< GDF 2 (BioSig writes version 2.51): float32 samples in µV, events in the GDF
          ///< event table as free text
};

/// Writes `recording` (µV, any channel count ≥ 1, rate > 0) with every event to `path`,
/// replacing it. Events keep onset and duration (rounded to the nearest sample) and the label as
/// free text (an empty label is written as the decimal code); read back, `code` is the index of
/// the label in the file's description table, not the original code. At most 255 distinct labels.
/// The rate must be a whole number of Hz or a sample-exact fraction BioSig can store.
/// Errors: InvalidInput (no channels or samples, rate <= 0, NaN/Inf samples, an event before 0
/// or after the end, more than 255 distinct labels, labels longer than 255 bytes),
/// Io (BioSig could not create/write the file, with BioSig's message; or the file written does
/// not read back with the same channels, samples and events: a full disk or a file size limit).
/// Thread-safe (BioSig calls are serialised internally).
[[nodiscard]] Result<void> writeRecording(const Recording& recording,
                                          const std::filesystem::path& path,
                                          RecordingFormat format = RecordingFormat::Gdf2);

} // namespace neurohand::engine::data
