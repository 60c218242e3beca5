// SPDX-License-Identifier: GPL-3.0-or-later
// Mapping a source's channel labels onto the model's 12 electrodes.
#pragma once

#include "neurohand/engine/eeg_types.h"
#include "neurohand/engine/error.h"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace neurohand::engine::dsp {

/// The 12 electrodes shared by WAY-EEG-GAL and the Emotiv EPOC+, in model row order.
inline const std::vector<std::string> kModelChannels = {"F7", "F3", "FC5", "T7",  "P7", "O1",
                                                        "O2", "P8", "T8",  "FC6", "F4", "F8"};

/// Canonical form of an electrode label: upper case, surrounding blanks and padding dots removed,
/// a leading "EEG" / "EEG:" / "EEG-" prefix dropped, and old 10-20 names mapped to 10-10 ones
/// (T3→T7, T4→T8, T5→P7, T6→P8). "Fc5." → "FC5", "EEG T3" → "T7", "eeg:C3" → "C3".
[[nodiscard]] std::string canonicalLabel(std::string_view label);

/// Row selection from a source channel order into a target order (default: kModelChannels).
/// Immutable after construction; `apply` may be called from any thread.
class Montage {
public:
    /// Matches every target label against `sourceLabels` with canonicalLabel() on both sides.
    /// Errors (InvalidInput): a target label missing from the source (the detail names it and
    /// lists the source labels), a target label matched by two source channels, an empty target.
    [[nodiscard]] static Result<Montage>
    fromLabels(const std::vector<std::string>& sourceLabels,
               const std::vector<std::string>& target = kModelChannels);

    /// Target labels, in output row order.
    [[nodiscard]] const std::vector<std::string>& targetLabels() const noexcept { return m_target; }
    /// For each output row, the source row it is taken from.
    [[nodiscard]] const std::vector<int>& sourceIndices() const noexcept { return m_indices; }
    /// Number of source channels the montage expects.
    [[nodiscard]] int sourceChannelCount() const noexcept { return m_sourceCount; }

    /// `out` = the selected rows of `in` (resized to targetLabels().size() × in.cols()).
    /// Precondition: in.rows() == sourceChannelCount() (checked with an InvalidInput error).
    [[nodiscard]] Result<void> apply(const SampleMatrix& in, SampleMatrix& out) const;

private:
    std::vector<std::string> m_target;
    std::vector<int> m_indices;
    int m_sourceCount = 0;
};

} // namespace neurohand::engine::dsp
