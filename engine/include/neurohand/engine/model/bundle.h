// SPDX-License-Identifier: GPL-3.0-or-later
// The model bundle: a folder with encoder.onnx, classifier.xml, preprocess.json and model.json,
// loaded atomically (every part checked) and written atomically (temporary folder, then rename).
#pragma once

#include <neurohand/engine/dsp/preprocess_config.h>
#include <neurohand/engine/eeg_types.h>
#include <neurohand/engine/error.h>
#include <neurohand/engine/model/classifier.h>
#include <neurohand/engine/model/encoder.h>
#include <neurohand/engine/model/features.h>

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
/// Fitted feature extractor of a "features:<kind>" decoder (CSP filters, tangent-space
/// reference, covariance channel count); OpenCV FileStorage.
inline constexpr const char* kFeaturesFile = "features.xml";

/// model.json "decoder" of a CAE bundle: encoder.onnx + a classifier on its latent.
inline constexpr const char* kCaeDecoder = "cae";
/// Prefix of a window decoder: "features:csp", "features:tangent-space",
/// "features:covariance" — features.xml + a classifier on those features, no encoder.
inline constexpr const char* kFeaturesDecoderPrefix = "features:";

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
    int latentDims = 0; ///< classifier input length: CAE latent, or feature count
    std::vector<TrainingFile> trainingFiles;
    std::map<std::string, std::size_t> windowsPerClass; ///< "rest", "move"
    nlohmann::json training = nlohmann::json::object(); ///< hyper-parameters, seed, timings
    nlohmann::json metrics = nlohmann::json::object();  ///< validation metrics and protocol
    /// "cae" (default; also when model.json has no "decoder") or "features:<kind>".
    std::string decoder = kCaeDecoder;
};

/// What writeBundle() needs: the exported encoder files (CAE decoder) or a fitted feature
/// extractor (window decoder), and a trained classifier.
struct BundleParts {
    std::filesystem::path encoderOnnx;     ///< CAE: required, copied as encoder.onnx
    std::filesystem::path encoderFp16Onnx; ///< optional (empty = none)
    const Classifier* classifier = nullptr;
    dsp::PreprocessConfig preprocess; ///< with normalisation filled in
    ModelInfo info;
    /// Window decoder: saved as features.xml; info.decoder must then be "features:" + its
    /// kind. encoderOnnx may be empty (an encoder given anyway is copied, but not used).
    const FeatureExtractor* features = nullptr;
};

/// Writes a bundle folder at `target`: every part goes into a temporary sibling folder, which is
/// read back (ModelBundle::load), synced to the disk (every file and the folder) and only then
/// renamed to `target`, so a failure, a kill or a power cut never leaves a partial bundle. An
/// existing `target` is replaced only when `overwrite` (else InvalidInput) and only when it is a
/// bundle folder (it holds model.json; else InvalidInput, nothing replaced), in one step: the two
/// folders exchange names (renameat2 RENAME_EXCHANGE) and the old one is removed afterwards;
/// where the file system has no exchange, the old folder is removed only after the new one
/// took its name. Leftovers of writes killed part-way (".<name>.partial-…" beside `target`,
/// older than an hour) are removed first. Io on file errors.
[[nodiscard]] Result<void> writeBundle(const std::filesystem::path& target,
                                       const BundleParts& parts, bool overwrite = false);

/// A loaded, verified bundle. Move-only; predict() is for one thread at a time.
class ModelBundle {
public:
    /// Loads and verifies every part: model.json parses with the expected version and fields;
    /// each part listed there exists with the recorded SHA-256 (a changed file is refused);
    /// preprocess.json is a valid PreprocessConfig with `channels` channels and normalisation;
    /// for a "cae" decoder the encoder accepts channels × samples windows and yields latentDims
    /// values; for "features:<kind>" features.xml holds a fitted extractor of that kind on
    /// `channels` channels yielding latentDims values; the classifier loads, has that kind and
    /// takes latentDims features. ModelInvalid otherwise, with a detail that starts with the
    /// part's file name.
    [[nodiscard]] static Result<ModelBundle> load(const std::filesystem::path& folder);

    [[nodiscard]] const std::filesystem::path& folder() const noexcept { return m_folder; }
    /// The SHA-256 (64 lower-case hex digits) of the model.json bytes this bundle was loaded
    /// from. model.json holds the hashes of the parts, so it names the whole bundle; the
    /// records keep it, and it is compared with what was accepted without reading the file
    /// again (a file replaced after the load cannot slip in between).
    [[nodiscard]] const std::string& fingerprint() const noexcept { return m_fingerprint; }
    [[nodiscard]] const ModelInfo& info() const noexcept { return m_info; }
    [[nodiscard]] const dsp::PreprocessConfig& preprocess() const noexcept { return m_preprocess; }
    /// The CAE encoder; not loaded (latentDims() == 0) when hasEncoder() is false.
    [[nodiscard]] const OnnxEncoder& encoder() const noexcept { return m_encoder; }
    [[nodiscard]] const Classifier& classifier() const noexcept { return *m_classifier; }
    /// True for a "cae" decoder.
    [[nodiscard]] bool hasEncoder() const noexcept { return m_features == nullptr; }
    /// The window decoder's extractor, or nullptr for a "cae" decoder.
    [[nodiscard]] const FeatureExtractor* features() const noexcept { return m_features.get(); }

    /// Classifier input of one preprocessed, normalised window: the CAE latent or the
    /// window decoder's features.
    [[nodiscard]] Result<Eigen::VectorXf> featuresOf(const SampleMatrix& window) const;
    /// Class (0 rest, 1 move) of one preprocessed, normalised window (channels × samples).
    [[nodiscard]] Result<int> predict(const SampleMatrix& window) const;
    /// P(move) of that window: Classifier::probability() of its features; >= 0.5 exactly when
    /// predict() gives 1.
    [[nodiscard]] Result<double> probability(const SampleMatrix& window) const;

private:
    std::filesystem::path m_folder;
    std::string m_fingerprint;
    ModelInfo m_info;
    dsp::PreprocessConfig m_preprocess;
    OnnxEncoder m_encoder;
    std::unique_ptr<FeatureExtractor> m_features;
    std::unique_ptr<Classifier> m_classifier;
};

/// model.json ⇄ ModelInfo (without the "parts" table, which writeBundle/load handle).
[[nodiscard]] nlohmann::json toJson(const ModelInfo& info);
[[nodiscard]] Result<ModelInfo> modelInfoFromJson(const nlohmann::json& json);

/// Current UTC time as "YYYY-MM-DDTHH:MM:SSZ".
[[nodiscard]] std::string utcNow();

} // namespace neurohand::engine::model
