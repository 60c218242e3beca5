// SPDX-License-Identifier: GPL-3.0-or-later
// Evaluation protocols: how windows are divided into train / validation / test folds.
#pragma once

#include <neurohand/engine/error.h>
#include <neurohand/engine/model/dataset.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace neurohand::engine::model {

/// The protocols of issue #4.
enum class Protocol {
    RandomWindows, ///< (a) the method's random stratified 70/15/15 split; LEAKS across overlapping
                   ///< windows of one block
    KFold,         ///< (b) stratified k-fold over blocks (grouped: a block never straddles)
    LeaveOneGroup, ///< (c) leave one file / run / subject out
    TrainTest,     ///< (d) train on some files, test on others
    /// (e) pooled runs, leave one run out: for every run, train on all the other runs together
    /// and test on it (grouped by run, as (c) with GroupBy::Run); folds are named by run and
    /// task ("leave out R04 (imagined)").
    LeaveOneRunOut,
};

/// What (c) groups by.
enum class GroupBy { File, Run, Subject };

/// One fold: indices into the dataset. `validation` is carved from the training side only
/// (grouped by block, except for protocol (a)), for early stopping and hyper-parameter choice.
struct Fold {
    std::string name; ///< e.g. "R03->R07", "fold 2/5", "random 70/15/15"
    std::vector<std::size_t> train;
    std::vector<std::size_t> validation;
    std::vector<std::size_t> test;
};

/// Protocol parameters.
struct SplitOptions {
    Protocol protocol = Protocol::TrainTest;
    std::size_t folds = 5;               ///< (b)
    GroupBy groupBy = GroupBy::File;     ///< (c)
    std::vector<std::string> trainFiles; ///< (d): files (as in WindowDataset::files) to train on
    std::vector<std::string> testFiles;  ///< (d): files to test on
    double validationFraction = 0.15;    ///< share of the training blocks held out for validation
    std::uint64_t seed = 1;
    std::size_t minPerClass = 5; ///< every train and test side needs this many windows per class
};

/// Whether the protocol leaks information between train and test (only (a) does).
[[nodiscard]] bool protocolLeaks(Protocol protocol) noexcept;

/// Stable name: "a-random-windows", "b-kfold", "c-leave-one-group-out", "d-train-test",
/// "e-leave-one-run-out".
[[nodiscard]] std::string_view toString(Protocol protocol) noexcept;

/// Parses "a" … "e" or the names above.
[[nodiscard]] Result<Protocol> parseProtocol(std::string_view text);

/// Parses "file", "run", "subject".
[[nodiscard]] Result<GroupBy> parseGroupBy(std::string_view text);

/// Run ("R03", "series2") or subject ("S001", "subj1") of a file name; the stem if none matches.
[[nodiscard]] std::string groupOfFile(std::string_view path, GroupBy by);

/// What the subject did in a recording, from its file name: PhysioNet eegmmidb runs
/// (SxxxRyy: R01/R02 "baseline", R03/R05/R07/R09/R11/R13 "executed", R04/R06/R08/R10/R12/R14
/// "imagined"); "unknown" for any other name.
[[nodiscard]] std::string runTask(std::string_view path);

/// Folds for `dataset` under `options`. Fails with InvalidInput when a side would hold fewer than
/// `minPerClass` windows of a class, when (d) names a file not in the dataset, or when (c) has
/// fewer than two groups. Deterministic for a given seed.
[[nodiscard]] Result<std::vector<Fold>> makeFolds(const WindowDataset& dataset,
                                                  const SplitOptions& options);

/// Splits `indices` by block into (keep, heldOut) with about `fraction` of each class's blocks
/// held out; used for validation sets and inner hyper-parameter folds.
void splitBlocks(const WindowDataset& dataset, const std::vector<std::size_t>& indices,
                 double fraction, std::uint64_t seed, std::vector<std::size_t>& keep,
                 std::vector<std::size_t>& heldOut);

} // namespace neurohand::engine::model
