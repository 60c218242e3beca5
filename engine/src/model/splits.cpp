// SPDX-License-Identifier: GPL-3.0-or-later
#include "random.h"

#include <neurohand/engine/model/splits.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <set>

namespace neurohand::engine::model {

bool protocolLeaks(Protocol protocol) noexcept {
    return protocol == Protocol::RandomWindows;
}

std::string_view toString(Protocol protocol) noexcept {
    switch (protocol) {
    case Protocol::RandomWindows:
        return "a-random-windows";
    case Protocol::KFold:
        return "b-kfold";
    case Protocol::LeaveOneGroup:
        return "c-leave-one-group-out";
    case Protocol::TrainTest:
        return "d-train-test";
    case Protocol::LeaveOneRunOut:
        return "e-leave-one-run-out";
    }
    return "unknown";
}

Result<Protocol> parseProtocol(std::string_view text) {
    for (const Protocol p : {Protocol::RandomWindows, Protocol::KFold, Protocol::LeaveOneGroup,
                             Protocol::TrainTest, Protocol::LeaveOneRunOut}) {
        const std::string_view name = toString(p);
        if (text == name || text == name.substr(0, 1)) {
            return p;
        }
    }
    return fail(ErrorCode::InvalidInput,
                "unknown protocol '" + std::string(text) + "' (expected a, b, c, d or e)");
}

Result<GroupBy> parseGroupBy(std::string_view text) {
    if (text == "file") {
        return GroupBy::File;
    }
    if (text == "run") {
        return GroupBy::Run;
    }
    if (text == "subject") {
        return GroupBy::Subject;
    }
    return fail(ErrorCode::InvalidInput,
                "unknown grouping '" + std::string(text) + "' (expected file, run or subject)");
}

std::string runTask(std::string_view path) {
    static const std::regex eegmmidb(R"(^S\d{3}R(\d{2})$)");
    const std::string stem = std::filesystem::path(std::string(path)).stem().string();
    std::smatch m;
    if (!std::regex_match(stem, m, eegmmidb)) {
        return "unknown";
    }
    const int run = std::stoi(m[1].str());
    if (run == 1 || run == 2) {
        return "baseline";
    }
    if (run >= 3 && run <= 14) {
        return run % 2 == 1 ? "executed" : "imagined";
    }
    return "unknown";
}

std::string groupOfFile(std::string_view path, GroupBy by) {
    const std::string stem = std::filesystem::path(std::string(path)).stem().string();
    if (by == GroupBy::File) {
        return std::string(path);
    }
    std::smatch match;
    if (by == GroupBy::Run) {
        static const std::regex kRun(R"((R\d+)$|(series\d+))", std::regex::icase);
        if (std::regex_search(stem, match, kRun)) {
            return match.str(0);
        }
    } else {
        static const std::regex kSubject(R"(^(S\d+)|(subj\d+))", std::regex::icase);
        if (std::regex_search(stem, match, kSubject)) {
            return match.str(0);
        }
    }
    return stem;
}

namespace {

struct Block {
    int label = 0;
    std::vector<std::size_t> windows;
};

// Blocks of `indices`, in order of first appearance, labelled by their majority label.
std::vector<Block> blocksOf(const WindowDataset& dataset, const std::vector<std::size_t>& indices) {
    std::map<std::string, std::size_t> position;
    std::vector<Block> blocks;
    for (const std::size_t i : indices) {
        const auto [it, inserted] = position.try_emplace(dataset.blockKey(i), blocks.size());
        if (inserted) {
            blocks.emplace_back();
        }
        blocks[it->second].windows.push_back(i);
    }
    for (Block& block : blocks) {
        std::size_t ones = 0;
        for (const std::size_t i : block.windows) {
            ones += dataset.labels[i] == 1 ? 1U : 0U;
        }
        block.label = 2 * ones > block.windows.size() ? 1 : 0;
        if (ones == 0 && !block.windows.empty()) {
            block.label = dataset.labels[block.windows.front()];
        }
    }
    return blocks;
}

Result<void> checkSide(const WindowDataset& dataset, const std::vector<std::size_t>& side,
                       const std::string& what, std::size_t minPerClass) {
    std::map<int, std::size_t> counts;
    for (const std::size_t i : side) {
        ++counts[dataset.labels[i]];
    }
    for (const int label : {0, 1}) {
        if (counts[label] < minPerClass) {
            return fail(ErrorCode::InvalidInput, what + " has " + std::to_string(counts[label]) +
                                                     " windows of class " + std::to_string(label) +
                                                     ", the protocol needs at least " +
                                                     std::to_string(minPerClass));
        }
    }
    return {};
}

void finishFold(const WindowDataset& dataset, Fold& fold, const SplitOptions& options,
                std::uint64_t seed) {
    std::vector<std::size_t> train;
    std::vector<std::size_t> validation;
    splitBlocks(dataset, fold.train, options.validationFraction, seed, train, validation);
    fold.train = std::move(train);
    fold.validation = std::move(validation);
}

bool fileMatches(const std::string& datasetFile, const std::string& requested) {
    if (datasetFile == requested) {
        return true;
    }
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::equivalent(fs::path(datasetFile), fs::path(requested), ec)) {
        return true;
    }
    return fs::path(datasetFile).filename() == fs::path(requested).filename();
}

} // namespace

void splitBlocks(const WindowDataset& dataset, const std::vector<std::size_t>& indices,
                 double fraction, std::uint64_t seed, std::vector<std::size_t>& keep,
                 std::vector<std::size_t>& heldOut) {
    keep.clear();
    heldOut.clear();
    std::vector<Block> blocks = blocksOf(dataset, indices);
    detail::SplitMix64 rng(seed ^ 0x5A17B10C5ULL);
    for (const int label : {0, 1}) {
        std::vector<std::size_t> ofClass;
        for (std::size_t b = 0; b < blocks.size(); ++b) {
            if (blocks[b].label == label) {
                ofClass.push_back(b);
            }
        }
        rng.shuffle(ofClass);
        auto held = static_cast<std::size_t>(fraction * static_cast<double>(ofClass.size()) + 0.5);
        if (fraction > 0.0 && held == 0 && ofClass.size() >= 2) {
            held = 1;
        }
        for (std::size_t j = 0; j < ofClass.size(); ++j) {
            auto& target = j < held ? heldOut : keep;
            const auto& windows = blocks[ofClass[j]].windows;
            target.insert(target.end(), windows.begin(), windows.end());
        }
    }
    std::sort(keep.begin(), keep.end());
    std::sort(heldOut.begin(), heldOut.end());
}

Result<std::vector<Fold>> makeFolds(const WindowDataset& dataset, const SplitOptions& options) {
    std::vector<Fold> folds;
    std::vector<std::size_t> all(dataset.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i] = i;
    }
    switch (options.protocol) {
    case Protocol::RandomWindows: {
        Fold fold;
        fold.name = "random 70/15/15 (leaks across overlapping windows)";
        detail::SplitMix64 rng(options.seed);
        for (const int label : {0, 1}) {
            std::vector<std::size_t> ofClass;
            for (const std::size_t i : all) {
                if (dataset.labels[i] == label) {
                    ofClass.push_back(i);
                }
            }
            rng.shuffle(ofClass);
            const auto nTrain =
                static_cast<std::size_t>(0.70 * static_cast<double>(ofClass.size()));
            const auto nVal = static_cast<std::size_t>(0.15 * static_cast<double>(ofClass.size()));
            for (std::size_t j = 0; j < ofClass.size(); ++j) {
                (j < nTrain          ? fold.train
                 : j < nTrain + nVal ? fold.validation
                                     : fold.test)
                    .push_back(ofClass[j]);
            }
        }
        std::sort(fold.train.begin(), fold.train.end());
        std::sort(fold.validation.begin(), fold.validation.end());
        std::sort(fold.test.begin(), fold.test.end());
        folds.push_back(std::move(fold));
        break;
    }
    case Protocol::KFold: {
        if (options.folds < 2) {
            return fail(ErrorCode::InvalidInput, "k-fold needs at least 2 folds");
        }
        std::vector<Block> blocks = blocksOf(dataset, all);
        std::vector<std::size_t> foldOfBlock(blocks.size(), 0);
        detail::SplitMix64 rng(options.seed);
        for (const int label : {0, 1}) {
            std::vector<std::size_t> ofClass;
            for (std::size_t b = 0; b < blocks.size(); ++b) {
                if (blocks[b].label == label) {
                    ofClass.push_back(b);
                }
            }
            rng.shuffle(ofClass);
            for (std::size_t j = 0; j < ofClass.size(); ++j) {
                foldOfBlock[ofClass[j]] = j % options.folds;
            }
        }
        for (std::size_t f = 0; f < options.folds; ++f) {
            Fold fold;
            fold.name = "fold " + std::to_string(f + 1) + "/" + std::to_string(options.folds);
            for (std::size_t b = 0; b < blocks.size(); ++b) {
                auto& side = foldOfBlock[b] == f ? fold.test : fold.train;
                side.insert(side.end(), blocks[b].windows.begin(), blocks[b].windows.end());
            }
            std::sort(fold.train.begin(), fold.train.end());
            std::sort(fold.test.begin(), fold.test.end());
            finishFold(dataset, fold, options, options.seed + f);
            folds.push_back(std::move(fold));
        }
        break;
    }
    case Protocol::LeaveOneGroup:
    case Protocol::LeaveOneRunOut: {
        const bool byRun = options.protocol == Protocol::LeaveOneRunOut;
        const GroupBy by = byRun ? GroupBy::Run : options.groupBy;
        std::vector<std::string> groupOf(dataset.size());
        std::vector<std::string> order;
        std::map<std::string, std::string> taskOf;
        std::set<std::string> seen;
        for (const std::size_t i : all) {
            groupOf[i] = groupOfFile(dataset.files[i], by);
            taskOf.emplace(groupOf[i], runTask(dataset.files[i]));
            if (seen.insert(groupOf[i]).second) {
                order.push_back(groupOf[i]);
            }
        }
        if (order.size() < 2) {
            return fail(ErrorCode::InvalidInput,
                        "leave-one-group-out needs at least two groups, the data has " +
                            std::to_string(order.size()));
        }
        for (std::size_t g = 0; g < order.size(); ++g) {
            Fold fold;
            fold.name = "leave out " + std::filesystem::path(order[g]).filename().string();
            if (byRun) {
                fold.name += " (" + taskOf[order[g]] + ")";
            }
            for (const std::size_t i : all) {
                (groupOf[i] == order[g] ? fold.test : fold.train).push_back(i);
            }
            finishFold(dataset, fold, options, options.seed + g);
            folds.push_back(std::move(fold));
        }
        break;
    }
    case Protocol::TrainTest: {
        if (options.trainFiles.empty() || options.testFiles.empty()) {
            return fail(ErrorCode::InvalidInput, "protocol d needs train files and test files");
        }
        Fold fold;
        auto stemsOf = [](const std::vector<std::string>& files) {
            std::string s;
            for (const auto& f : files) {
                s += (s.empty() ? "" : "+") + std::filesystem::path(f).stem().string();
            }
            return s;
        };
        fold.name = stemsOf(options.trainFiles) + "->" + stemsOf(options.testFiles);
        for (const auto* list : {&options.trainFiles, &options.testFiles}) {
            for (const auto& requested : *list) {
                const bool present =
                    std::any_of(dataset.files.begin(), dataset.files.end(),
                                [&](const std::string& f) { return fileMatches(f, requested); });
                if (!present) {
                    return fail(ErrorCode::InvalidInput,
                                requested + ": no labelled windows from this file in the data");
                }
            }
        }
        for (const std::size_t i : all) {
            const auto matchesAny = [&](const std::vector<std::string>& list) {
                return std::any_of(list.begin(), list.end(), [&](const std::string& r) {
                    return fileMatches(dataset.files[i], r);
                });
            };
            if (matchesAny(options.testFiles)) {
                fold.test.push_back(i);
            } else if (matchesAny(options.trainFiles)) {
                fold.train.push_back(i);
            }
        }
        finishFold(dataset, fold, options, options.seed);
        folds.push_back(std::move(fold));
        break;
    }
    }
    for (const Fold& fold : folds) {
        auto trainAll = fold.train;
        trainAll.insert(trainAll.end(), fold.validation.begin(), fold.validation.end());
        if (auto ok =
                checkSide(dataset, trainAll, fold.name + ": training side", options.minPerClass);
            !ok) {
            return std::unexpected(ok.error());
        }
        if (auto ok = checkSide(dataset, fold.test, fold.name + ": test side", options.minPerClass);
            !ok) {
            return std::unexpected(ok.error());
        }
    }
    return folds;
}

} // namespace neurohand::engine::model
