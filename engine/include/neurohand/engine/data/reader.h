// SPDX-License-Identifier: GPL-3.0-or-later
// Reading whole EEG recordings from files: BioSig formats, XDF, WAY-EEG-GAL CSV.
#pragma once

#include "neurohand/engine/eeg_types.h"
#include "neurohand/engine/error.h"

#include <filesystem>

namespace neurohand::engine::data {

/// Reads a whole recording into memory. The format is chosen from the content (and the name
/// for WAY-EEG-GAL):
/// - `*_data.csv`: WAY-EEG-GAL Kaggle layout, with its `*_events.csv` beside it (see
///   way_eeg_gal.h); format "WAY-EEG-GAL CSV".
/// - content starting "XDF:": the first stream of type EEG (else the first numeric stream with a
///   nominal rate), read by our own parser (chunks and samples checked against the stream
///   headers; XML through pugixml); string marker streams become events, onsets relative to the
///   first EEG timestamp (no clock-offset correction); format "XDF". libxdf 0.99 is not used:
///   it reads past its XML buffers on every file (found by ASan in the fuzz target) and crashes
///   on malformed headers.
/// - EDF, EDF+, BDF, GDF 1/2 (by content) and BrainVision (.vhdr text) through BioSig 2.5; their
///   headers (EDF+ annotation slots, GDF header 3, BrainVision data/marker files) are first
///   checked by our own code, so truncated or inconsistent headers give a byte offset and BioSig
///   never sees them. Format e.g. "EDF+", "BDF", "GDF 2.10", "BrainVision". Other formats BioSig
///   knows are refused: its readers for them crash on malformed files (found by fuzzing).
/// Channel labels are as in the file (padding kept, e.g. "Fc5."); annotation and status channels
/// are not data channels. Samples are in µV when the file states a voltage unit (V, mV, µV,
/// nV); channels without a voltage unit keep the file's physical values. Only channels at the
/// file's highest per-channel rate are kept. Events are sorted by onset, with onset and duration
/// in seconds; `label` is the file's description (EDF+ annotation text, BrainVision marker,
/// GDF event description) or the decimal code when there is none.
///
/// Errors: Io (missing/unreadable file), InvalidInput (not an EEG file, truncated or
/// inconsistent header — with the byte offset, sample rate 0, no channels, NaN/Inf samples —
/// naming channel and sample, CSV problems — naming file and line, missing events file).
/// Thread-safe (BioSig calls are serialised internally; while BioSig runs, the process's
/// stdout/stderr descriptors point to a capture file, so BioSig's messages never reach the
/// terminal).
[[nodiscard]] Result<Recording> readRecording(const std::filesystem::path& path);

} // namespace neurohand::engine::data
