// SPDX-License-Identifier: GPL-3.0-or-later
// The model bundle: a folder with encoder.onnx, classifier.xml, preprocess.json and model.json,
// loaded atomically (every part checked) and written atomically (temporary folder, then rename).
#pragma once

#include <neurohand/engine/dsp/preprocess_config.h>
#include <neurohand/engine/eeg_types.h>
#include <neurohand/engine/error.h>
#include <neurohand/engine/model/classifier.h>
#include <neurohand/engine/model/encoder.h>

#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace neurohand::engine::model {

/// Format version written to model.json; load() refuses other versions.
inline constexpr int kBundleFormatVersion = 1;

/// Part file names inside a bundle folder.
inline constexpr const char* kEncoderFile = "encoder.onnx";
inline constexpr const char* kEncoderFp16File = "encoder_fp16.onnx"; ///< optional
inline constexpr const char* kClassifierFile = "classifier.xml";
inline constexpr const char* kPreprocessFile = "preprocess.json";
inline constexpr const char* kModelFile = "model.json";

/// A recording the model was trained on.
struct TrainingFile {
    std::string path;   ///< as given to the trainer
    std::string sha256; ///< of the file content
    std::size_t windows = 0;
};

/// The content of model.json besides the part hashes.
struct ModelInfo {
    int formatVersion = kBundleFormatVersion;
    std::string createdUtc;     ///< ISO 8601, e.g. "2026-12-14T18:02:11Z"
    std::string generator;      ///< "neurohand-train 0.1.0"
    std::string classifierKind; ///< e.g. "adaboost-real"
    std::string labelRule;      ///< e.g. "eegmmidb"
    int channels = 12;
    int samples = 250;
    int latentDims = 0;
    std::vector<TrainingFile> trainingFiles;
    std::map<std::string, std::size_t> windowsPerClass; ///< "rest", "move"
    nlohmann::json training = nlohmann::json::object(); ///< hyper-parameters, seed, timings
    nlohmann::json metrics = nlohmann::json::object();  ///< validation metrics and protocol
};

/// What writeBundle() needs: the exported encoder files and a trained classifier.
struct BundleParts {
    std::filesystem::path encoderOnnx;     ///< required, copied as encoder.onnx
    std::filesystem::path encoderFp16Onnx; ///< optional (empty = none)
    const Classifier* classifier = nullptr;
    dsp::PreprocessConfig preprocess; ///< with normalisation filled in
    ModelInfo info;
};

/// Writes a bundle folder at `target`: every part goes into a temporary sibling folder which is
/// renamed to `target` only when complete, so a failure never leaves a partial bundle. An
/// existing `target` is replaced only when `overwrite` (else InvalidInput). Io on file errors.
[[nodiscard]] Result<void> writeBundle(const std::filesystem::path& target,
                                       const BundleParts& parts, bool overwrite = false);

/// A loaded, verified bundle. Move-only; predict() is for one thread at a time.
class ModelBundle {
public:
    /// Loads and verifies every part: model.json parses with the expected version and fields;
    /// each part listed there exists with the recorded SHA-256 (a changed file is refused);
    /// preprocess.json is a valid PreprocessConfig with `channels` channels and normalisation;
    /// the encoder accepts channels × samples windows and yields latentDims values; the
    /// classifier loads, has that kind and takes latentDims features. ModelInvalid otherwise,
    /// with a detail that starts with the part's file name.
    [[nodiscard]] static Result<ModelBundle> load(const std::filesystem::path& folder);

    [[nodiscard]] const std::filesystem::path& folder() const noexcept { return m_folder; }
    [[nodiscard]] const ModelInfo& info() const noexcept { return m_info; }
    [[nodiscard]] const dsp::PreprocessConfig& preprocess() const noexcept { return m_preprocess; }
    [[nodiscard]] const OnnxEncoder& encoder() const noexcept { return m_encoder; }
    [[nodiscard]] const Classifier& classifier() const noexcept { return *m_classifier; }

    /// Class (0 rest, 1 move) of one preprocessed, normalised window (channels × samples).
    [[nodiscard]] Result<int> predict(const SampleMatrix& window) const;

private:
    std::filesystem::path m_folder;
    ModelInfo m_info;
    dsp::PreprocessConfig m_preprocess;
    OnnxEncoder m_encoder;
    std::unique_ptr<Classifier> m_classifier;
};

/// model.json ⇄ ModelInfo (without the "parts" table, which writeBundle/load handle).
[[nodiscard]] nlohmann::json toJson(const ModelInfo& info);
[[nodiscard]] Result<ModelInfo> modelInfoFromJson(const nlohmann::json& json);

/// Current UTC time as "YYYY-MM-DDTHH:MM:SSZ".
[[nodiscard]] std::string utcNow();

} // namespace neurohand::engine::model
