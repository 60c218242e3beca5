// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/sha256.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <span>
#include <sstream>

namespace neurohand::engine::model {

namespace fs = std::filesystem;
using nlohmann::json;

std::string utcNow() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&now, &tm);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buffer;
}

json toJson(const ModelInfo& info) {
    json files = json::array();
    for (const auto& f : info.trainingFiles) {
        files.push_back({{"path", f.path}, {"sha256", f.sha256}, {"windows", f.windows}});
    }
    return {{"format_version", info.formatVersion},
            {"created_utc", info.createdUtc},
            {"generator", info.generator},
            {"classifier", info.classifierKind},
            {"decoder", info.decoder},
            {"label_rule", info.labelRule},
            {"channels", info.channels},
            {"samples", info.samples},
            {"latent_dims", info.latentDims},
            {"training_files", files},
            {"windows_per_class", info.windowsPerClass},
            {"training", info.training},
            {"metrics", info.metrics}};
}

Result<ModelInfo> modelInfoFromJson(const json& j) {
    ModelInfo info;
    const auto missing = [](const char* key) {
        return fail(ErrorCode::ModelInvalid,
                    std::string(kModelFile) + ": field '" + key + "' missing or of the wrong type");
    };
    if (!j.is_object()) {
        return fail(ErrorCode::ModelInvalid, std::string(kModelFile) + ": not a JSON object");
    }
    try {
        if (!j.contains("format_version") || !j["format_version"].is_number_integer()) {
            return missing("format_version");
        }
        info.formatVersion = j["format_version"].get<int>();
        if (info.formatVersion != kBundleFormatVersion) {
            return fail(ErrorCode::ModelInvalid, std::string(kModelFile) + ": format_version " +
                                                     std::to_string(info.formatVersion) +
                                                     " is not supported (expected " +
                                                     std::to_string(kBundleFormatVersion) + ")");
        }
        for (const char* key : {"created_utc", "generator", "classifier", "label_rule"}) {
            if (!j.contains(key) || !j[key].is_string()) {
                return missing(key);
            }
        }
        for (const char* key : {"channels", "samples", "latent_dims"}) {
            if (!j.contains(key) || !j[key].is_number_integer() || j[key].get<int>() <= 0) {
                return missing(key);
            }
        }
        info.createdUtc = j["created_utc"].get<std::string>();
        info.generator = j["generator"].get<std::string>();
        info.classifierKind = j["classifier"].get<std::string>();
        info.labelRule = j["label_rule"].get<std::string>();
        info.channels = j["channels"].get<int>();
        info.samples = j["samples"].get<int>();
        info.latentDims = j["latent_dims"].get<int>();
        // Bundles written before window decoders existed carry no "decoder": a CAE.
        if (j.contains("decoder")) {
            if (!j["decoder"].is_string()) {
                return missing("decoder");
            }
            info.decoder = j["decoder"].get<std::string>();
        }
        if (info.decoder != kCaeDecoder && !info.decoder.starts_with(kFeaturesDecoderPrefix)) {
            return fail(ErrorCode::ModelInvalid, std::string(kModelFile) + ": decoder '" +
                                                     info.decoder +
                                                     "' is neither 'cae' nor 'features:<kind>'");
        }
        if (!j.contains("training_files") || !j["training_files"].is_array()) {
            return missing("training_files");
        }
        for (const auto& f : j["training_files"]) {
            info.trainingFiles.push_back({f.at("path").get<std::string>(),
                                          f.at("sha256").get<std::string>(),
                                          f.at("windows").get<std::size_t>()});
        }
        if (!j.contains("windows_per_class") || !j["windows_per_class"].is_object()) {
            return missing("windows_per_class");
        }
        info.windowsPerClass = j["windows_per_class"].get<std::map<std::string, std::size_t>>();
        info.training = j.value("training", json::object());
        info.metrics = j.value("metrics", json::object());
    } catch (const json::exception& e) {
        return fail(ErrorCode::ModelInvalid, std::string(kModelFile) + ": " + e.what());
    }
    return info;
}

namespace {

Result<void> writeText(const fs::path& path, const std::string& text) {
    errno = 0;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
        const int error = errno;
        return fail(ErrorCode::Io, path.filename().string() + ": write failed" +
                                       (error != 0 ? " (" + std::string(std::strerror(error)) + ")"
                                                   : std::string()));
    }
    return {};
}

Result<std::string> readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return fail(ErrorCode::ModelInvalid, path.filename().string() + ": missing or unreadable");
    }
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

Result<void> writeParts(const fs::path& dir, const BundleParts& parts) {
    std::error_code ec;
    json partTable = json::object();
    const auto record = [&](const char* name) -> Result<void> {
        auto hash = sha256OfFile(dir / name);
        if (!hash) {
            return std::unexpected(hash.error());
        }
        partTable[name] = {{"sha256", *hash}, {"bytes", fs::file_size(dir / name, ec)}};
        return {};
    };
    const bool windowDecoder = parts.info.decoder != kCaeDecoder;
    if (windowDecoder) {
        if (parts.features == nullptr ||
            parts.info.decoder != kFeaturesDecoderPrefix + parts.features->kind()) {
            return fail(ErrorCode::InvalidInput,
                        "bundle: decoder '" + parts.info.decoder +
                            "' needs the fitted feature extractor of that kind");
        }
        if (auto ok = parts.features->save(dir / kFeaturesFile); !ok) {
            return ok;
        }
        if (auto ok = record(kFeaturesFile); !ok) {
            return ok;
        }
    } else if (parts.encoderOnnx.empty()) {
        return fail(ErrorCode::InvalidInput, "bundle: a 'cae' decoder needs encoder.onnx");
    }
    if (!parts.encoderOnnx.empty()) {
        fs::copy_file(parts.encoderOnnx, dir / kEncoderFile, fs::copy_options::overwrite_existing,
                      ec);
        if (ec) {
            return fail(ErrorCode::Io,
                        parts.encoderOnnx.string() + ": cannot copy (" + ec.message() + ")");
        }
        if (auto ok = record(kEncoderFile); !ok) {
            return ok;
        }
    }
    if (!parts.encoderFp16Onnx.empty()) {
        fs::copy_file(parts.encoderFp16Onnx, dir / kEncoderFp16File,
                      fs::copy_options::overwrite_existing, ec);
        if (ec) {
            return fail(ErrorCode::Io,
                        parts.encoderFp16Onnx.string() + ": cannot copy (" + ec.message() + ")");
        }
        if (auto ok = record(kEncoderFp16File); !ok) {
            return ok;
        }
    }
    if (parts.classifier == nullptr) {
        return fail(ErrorCode::InvalidInput, "bundle: no classifier");
    }
    if (auto ok = parts.classifier->save(dir / kClassifierFile); !ok) {
        return ok;
    }
    if (auto ok = record(kClassifierFile); !ok) {
        return ok;
    }
    if (auto ok = parts.preprocess.validate(); !ok) {
        return fail(ErrorCode::InvalidInput,
                    std::string(kPreprocessFile) + ": " + ok.error().detail);
    }
    if (auto ok = writeText(dir / kPreprocessFile, parts.preprocess.toJson().dump(2) + '\n'); !ok) {
        return ok;
    }
    if (auto ok = record(kPreprocessFile); !ok) {
        return ok;
    }
    json model = toJson(parts.info);
    model["parts"] = partTable;
    return writeText(dir / kModelFile, model.dump(2) + '\n');
}

/// fsync of a file or a folder: its contents (a folder: its entries) are on the disk when it
/// returns, not only in the page cache. Io naming the path.
Result<void> syncPath(const fs::path& path, bool directory) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | (directory ? O_DIRECTORY : 0));
    if (fd < 0) {
        return fail(ErrorCode::Io,
                    path.string() + ": cannot open to sync (" + std::strerror(errno) + ")");
    }
    const int rc = ::fsync(fd);
    const int error = errno;
    ::close(fd);
    if (rc != 0) {
        return fail(ErrorCode::Io, path.string() + ": sync failed (" + std::strerror(error) + ")");
    }
    return {};
}

/// Every file of `dir`, then `dir` itself.
Result<void> syncFolder(const fs::path& dir) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        if (entry.is_regular_file(ec)) {
            if (auto ok = syncPath(entry.path(), false); !ok) {
                return ok;
            }
        }
    }
    if (ec) {
        return fail(ErrorCode::Io, dir.string() + ": cannot list (" + ec.message() + ")");
    }
    return syncPath(dir, true);
}

/// Removes a folder tree that may have been made read-only (a clinic's administrator protects
/// the bundle it installed): the owner's write permission is given back to every folder in it
/// first, without which a user other than root cannot unlink the parts. A tree the user does
/// not own stays, as before.
void removeTree(const fs::path& root) {
    std::error_code ec;
    if (fs::is_directory(root, ec)) {
        fs::permissions(root, fs::perms::owner_all, fs::perm_options::add, ec);
        for (auto it = fs::recursive_directory_iterator(root, ec);
             !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
            if (it->is_directory(ec)) {
                fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add, ec);
            }
        }
    }
    fs::remove_all(root, ec);
}

/// Removes what writes of `absolute` killed part-way left beside it (".<name>.partial-…",
/// with or without ".old"), when older than an hour: a write under way now is younger.
void removeStalePartials(const fs::path& absolute) {
    std::error_code ec;
    const std::string prefix = "." + absolute.filename().string() + ".partial-";
    const auto now = fs::file_time_type::clock::now();
    for (const auto& entry : fs::directory_iterator(absolute.parent_path(), ec)) {
        const std::string name = entry.path().filename().string();
        if (!name.starts_with(prefix) || !entry.is_directory(ec)) {
            continue;
        }
        const auto written = fs::last_write_time(entry.path(), ec);
        if (!ec && now - written > std::chrono::hours(1)) {
            removeTree(entry.path());
        }
    }
}

} // namespace

Result<void> writeBundle(const fs::path& target, const BundleParts& parts, bool overwrite) {
    std::error_code ec;
    const fs::path absolute = fs::absolute(target, ec);
    if (fs::exists(absolute, ec) && !overwrite) {
        return fail(ErrorCode::InvalidInput, absolute.string() + ": already exists");
    }
    // Overwriting replaces a bundle, never a folder of something else (or a file).
    if (fs::exists(absolute, ec) &&
        (!fs::is_directory(absolute, ec) || !fs::is_regular_file(absolute / kModelFile, ec))) {
        return fail(ErrorCode::InvalidInput, absolute.string() +
                                                 ": exists and is not a model bundle (no " +
                                                 kModelFile + "); nothing was replaced");
    }
    fs::create_directories(absolute.parent_path(), ec);
    if (ec) {
        return fail(ErrorCode::Io,
                    absolute.parent_path().string() + ": cannot create (" + ec.message() + ")");
    }
    removeStalePartials(absolute);
    const fs::path temporary =
        absolute.parent_path() /
        ("." + absolute.filename().string() + ".partial-" +
         std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directory(temporary, ec);
    if (ec) {
        return fail(ErrorCode::Io, temporary.string() + ": cannot create (" + ec.message() + ")");
    }
    if (auto ok = writeParts(temporary, parts); !ok) {
        fs::remove_all(temporary, ec);
        if (ok.error().code == ErrorCode::Io) {
            return fail(ErrorCode::Io,
                        absolute.string() + ": " + ok.error().detail + "; nothing was replaced");
        }
        return ok;
    }
    // A part the disk did not take (a full disk under a stream or OpenCV's writer, which do
    // not say so) must not become a bundle that a session loads: the folder is read back first.
    if (auto back = ModelBundle::load(temporary); !back) {
        fs::remove_all(temporary, ec);
        return fail(ErrorCode::Io, absolute.string() + ": the bundle written does not read back (" +
                                       back.error().message() + "); nothing was replaced");
    }
    // On the disk before it takes the name: a power cut after the rename must not leave a
    // bundle folder whose parts are empty.
    if (auto synced = syncFolder(temporary); !synced) {
        fs::remove_all(temporary, ec);
        return fail(ErrorCode::Io,
                    absolute.string() + ": " + synced.error().detail + "; nothing was replaced");
    }
    if (fs::exists(absolute, ec)) {
        // Replaced in one step: the two folders exchange names (renameat2 RENAME_EXCHANGE), so
        // at every instant `target` is either the old bundle or the new one, whole; the old one
        // is removed afterwards under the temporary name.
        if (::renameat2(AT_FDCWD, temporary.c_str(), AT_FDCWD, absolute.c_str(), RENAME_EXCHANGE) ==
            0) {
            (void)syncPath(absolute.parent_path(), true);
            removeTree(temporary); // the old bundle, under the temporary name
            return {};
        }
        const int error = errno;
        if (error != EINVAL && error != ENOSYS && error != ENOTSUP) {
            fs::remove_all(temporary, ec);
            return fail(ErrorCode::Io, absolute.string() + ": cannot replace (" +
                                           std::strerror(error) + "); nothing was replaced");
        }
        // A file system without the exchange: the old bundle steps aside, the new one takes its
        // name, and the old one is removed only then (or put back when the new one cannot).
        const fs::path old = temporary.string() + ".old";
        fs::rename(absolute, old, ec);
        if (ec) {
            const std::string message = ec.message();
            fs::remove_all(temporary, ec);
            return fail(ErrorCode::Io, absolute.string() + ": cannot replace (" + message + ")");
        }
        fs::rename(temporary, absolute, ec);
        if (ec) {
            const std::string message = ec.message();
            fs::rename(old, absolute, ec);
            fs::remove_all(temporary, ec);
            return fail(ErrorCode::Io, absolute.string() + ": cannot rename into place (" +
                                           message + "); the old bundle was kept");
        }
        (void)syncPath(absolute.parent_path(), true);
        removeTree(old);
        return {};
    }
    fs::rename(temporary, absolute, ec);
    if (ec) {
        const std::string message = ec.message();
        fs::remove_all(temporary, ec);
        return fail(ErrorCode::Io,
                    absolute.string() + ": cannot rename into place (" + message + ")");
    }
    if (auto synced = syncPath(absolute.parent_path(), true); !synced) {
        return fail(ErrorCode::Io, absolute.string() + ": " + synced.error().detail);
    }
    return {};
}

namespace {

constexpr double kMinThreshold = 0.01;
constexpr double kMaxThreshold = 0.99;

/// A calibrated bundle (training.calibration present) must carry the decision thresholds the
/// calibration wrote (training.calibration.decision, 0.01 <= off <= on <= 0.99): one whose
/// thresholds were removed or changed to something else is refused, not decoded with the
/// defaults unsaid. A trained bundle has no training.calibration and decodes with the policy's
/// defaults.
Result<void> checkDecision(const json& training) {
    const std::string field = std::string(kModelFile) + ": training.calibration.decision";
    if (!training.is_object()) {
        return fail(ErrorCode::ModelInvalid,
                    std::string(kModelFile) + ": training is not an object");
    }
    if (!training.contains("calibration")) {
        return {}; // a trained bundle: the policy's default thresholds
    }
    const json& calibration = training["calibration"];
    if (!calibration.is_object() || !calibration.contains("decision")) {
        return fail(ErrorCode::ModelInvalid,
                    field + " missing (training.calibration is there: a calibrated bundle)");
    }
    const json& d = calibration["decision"];
    if (!d.is_object()) {
        return fail(ErrorCode::ModelInvalid, field + " is not an object");
    }
    // The calibration chooses both on [0.01, 0.99] (calibration.cpp); anything else was not
    // written by it.
    double values[2] = {0.0, 0.0};
    const char* names[2] = {"on_threshold", "off_threshold"};
    for (int k = 0; k < 2; ++k) {
        if (!d.contains(names[k]) || !d[names[k]].is_number()) {
            return fail(ErrorCode::ModelInvalid,
                        field + "." + names[k] + " missing or not a number");
        }
        values[k] = d[names[k]].get<double>();
        if (!std::isfinite(values[k]) || values[k] < kMinThreshold || values[k] > kMaxThreshold) {
            return fail(ErrorCode::ModelInvalid, field + "." + names[k] + " is " +
                                                     d[names[k]].dump() + ", not in [0.01, 0.99]");
        }
    }
    if (values[1] > values[0]) {
        return fail(ErrorCode::ModelInvalid,
                    field + ": off_threshold " + d["off_threshold"].dump() +
                        " is above on_threshold " + d["on_threshold"].dump());
    }
    return {};
}

} // namespace

Result<ModelBundle> ModelBundle::load(const fs::path& folder) {
    ModelBundle bundle;
    bundle.m_folder = folder;
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) {
        return fail(ErrorCode::ModelInvalid, folder.string() + ": not a model bundle folder");
    }
    auto text = readText(folder / kModelFile);
    if (!text) {
        return std::unexpected(text.error());
    }
    bundle.m_fingerprint =
        sha256Hex(std::span(reinterpret_cast<const std::uint8_t*>(text->data()), text->size()));
    json model;
    try {
        model = json::parse(*text);
    } catch (const json::parse_error& e) {
        return fail(ErrorCode::ModelInvalid,
                    std::string(kModelFile) + ": corrupt JSON at byte " + std::to_string(e.byte));
    } catch (const json::exception& e) {
        // e.g. a number beyond a double's range ("1e400"): out_of_range, not a parse error
        return fail(ErrorCode::ModelInvalid, std::string(kModelFile) + ": " + e.what());
    }
    auto info = modelInfoFromJson(model);
    if (!info) {
        return std::unexpected(info.error());
    }
    bundle.m_info = std::move(*info);
    if (auto decision = checkDecision(bundle.m_info.training); !decision) {
        return std::unexpected(decision.error());
    }
    if (!model.contains("parts") || !model["parts"].is_object()) {
        return fail(ErrorCode::ModelInvalid, std::string(kModelFile) + ": field 'parts' missing");
    }
    const json& partTable = model["parts"];
    const bool windowDecoder = bundle.m_info.decoder != kCaeDecoder;
    for (const char* required :
         {windowDecoder ? kFeaturesFile : kEncoderFile, kClassifierFile, kPreprocessFile}) {
        if (!partTable.contains(required)) {
            return fail(ErrorCode::ModelInvalid,
                        std::string(required) + ": not listed in " + kModelFile);
        }
    }
    for (const auto& [name, entry] : partTable.items()) {
        const fs::path path = folder / name;
        if (name.find('/') != std::string::npos || name.find("..") != std::string::npos) {
            return fail(ErrorCode::ModelInvalid, name + ": part name must be a plain file name");
        }
        if (!fs::is_regular_file(path, ec)) {
            return fail(ErrorCode::ModelInvalid, name + ": part missing from the bundle");
        }
        auto hash = sha256OfFile(path);
        if (!hash) {
            return fail(ErrorCode::ModelInvalid, name + ": unreadable");
        }
        if (!entry.is_object() || !entry.contains("sha256") || !entry["sha256"].is_string() ||
            entry["sha256"].get<std::string>() != *hash) {
            return fail(ErrorCode::ModelInvalid,
                        name + ": content changed (SHA-256 differs from " + kModelFile + ")");
        }
    }
    auto preprocessText = readText(folder / kPreprocessFile);
    if (!preprocessText) {
        return std::unexpected(preprocessText.error());
    }
    try {
        auto config = dsp::PreprocessConfig::fromJson(json::parse(*preprocessText));
        if (!config) {
            return fail(ErrorCode::ModelInvalid,
                        std::string(kPreprocessFile) + ": " + config.error().detail);
        }
        bundle.m_preprocess = std::move(*config);
    } catch (const json::parse_error& e) {
        return fail(ErrorCode::ModelInvalid, std::string(kPreprocessFile) +
                                                 ": corrupt JSON at byte " +
                                                 std::to_string(e.byte));
    } catch (const json::exception& e) {
        return fail(ErrorCode::ModelInvalid, std::string(kPreprocessFile) + ": " + e.what());
    }
    const auto channels = static_cast<std::size_t>(bundle.m_info.channels);
    if (bundle.m_preprocess.channelLabels.size() != channels) {
        return fail(ErrorCode::ModelInvalid,
                    std::string(kPreprocessFile) + ": " +
                        std::to_string(bundle.m_preprocess.channelLabels.size()) +
                        " channels, model.json says " + std::to_string(channels));
    }
    if (bundle.m_preprocess.normMean.size() != channels ||
        bundle.m_preprocess.normStd.size() != channels) {
        return fail(ErrorCode::ModelInvalid,
                    std::string(kPreprocessFile) + ": per-channel normalisation missing");
    }
    if (windowDecoder) {
        auto features = loadFeatureExtractor(folder / kFeaturesFile);
        if (!features) {
            return fail(ErrorCode::ModelInvalid,
                        std::string(kFeaturesFile) + ": " + features.error().detail);
        }
        if (kFeaturesDecoderPrefix + (*features)->kind() != bundle.m_info.decoder ||
            (*features)->channels() != bundle.m_info.channels ||
            (*features)->dims() != bundle.m_info.latentDims) {
            return fail(ErrorCode::ModelInvalid,
                        std::string(kFeaturesFile) + ": " + (*features)->kind() + " on " +
                            std::to_string((*features)->channels()) + " channels yielding " +
                            std::to_string((*features)->dims()) + " values, model.json says " +
                            bundle.m_info.decoder + " on " +
                            std::to_string(bundle.m_info.channels) + " yielding " +
                            std::to_string(bundle.m_info.latentDims));
        }
        bundle.m_features = std::move(*features);
    } else {
        auto encoder =
            OnnxEncoder::load(folder / kEncoderFile, bundle.m_info.channels, bundle.m_info.samples);
        if (!encoder) {
            return fail(ErrorCode::ModelInvalid,
                        std::string(kEncoderFile) + ": " + encoder.error().detail);
        }
        if (encoder->latentDims() != bundle.m_info.latentDims) {
            return fail(ErrorCode::ModelInvalid, std::string(kEncoderFile) + ": yields " +
                                                     std::to_string(encoder->latentDims()) +
                                                     " latent values, model.json says " +
                                                     std::to_string(bundle.m_info.latentDims));
        }
        bundle.m_encoder = std::move(*encoder);
    }
    auto classifier = loadClassifier(folder / kClassifierFile);
    if (!classifier) {
        return fail(ErrorCode::ModelInvalid,
                    std::string(kClassifierFile) + ": " + classifier.error().detail);
    }
    if ((*classifier)->kind() != bundle.m_info.classifierKind ||
        (*classifier)->dims() != bundle.m_info.latentDims) {
        return fail(ErrorCode::ModelInvalid,
                    std::string(kClassifierFile) + ": a " + (*classifier)->kind() + " on " +
                        std::to_string((*classifier)->dims()) + " features, model.json says " +
                        bundle.m_info.classifierKind + " on " +
                        std::to_string(bundle.m_info.latentDims));
    }
    bundle.m_classifier = std::move(*classifier);
    return bundle;
}

Result<Eigen::VectorXf> ModelBundle::featuresOf(const SampleMatrix& window) const {
    if (m_features != nullptr) {
        return m_features->extract(window);
    }
    return m_encoder.encode(window);
}

Result<int> ModelBundle::predict(const SampleMatrix& window) const {
    auto latent = featuresOf(window);
    if (!latent) {
        return std::unexpected(latent.error());
    }
    return m_classifier->predict(
        std::span<const float>(latent->data(), static_cast<std::size_t>(latent->size())));
}

Result<double> ModelBundle::probability(const SampleMatrix& window) const {
    auto latent = featuresOf(window);
    if (!latent) {
        return std::unexpected(latent.error());
    }
    return m_classifier->probability(
        std::span<const float>(latent->data(), static_cast<std::size_t>(latent->size())));
}

} // namespace neurohand::engine::model
