// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/model/sha256.h>

#include <openssl/evp.h>

#include <array>
#include <fstream>
#include <memory>
#include <vector>

namespace neurohand::engine::model {

namespace {

// OpenSSL's EVP digest: the well-kept implementation, not our own.
class Sha256 {
public:
    Sha256()
        : m_context(EVP_MD_CTX_new(), &EVP_MD_CTX_free) {
        if (!m_context || EVP_DigestInit_ex(m_context.get(), EVP_sha256(), nullptr) != 1) {
            m_context.reset();
        }
    }

    [[nodiscard]] bool ok() const noexcept { return m_context != nullptr; }

    bool update(const void* data, std::size_t size) {
        return ok() && EVP_DigestUpdate(m_context.get(), data, size) == 1;
    }

    [[nodiscard]] Result<std::string> finish() {
        std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
        unsigned int length = 0;
        if (!ok() || EVP_DigestFinal_ex(m_context.get(), digest.data(), &length) != 1) {
            return fail(ErrorCode::Io, "SHA-256: OpenSSL digest failed");
        }
        static constexpr char kHex[] = "0123456789abcdef";
        std::string hex;
        hex.reserve(2U * length);
        for (unsigned int i = 0; i < length; ++i) {
            hex.push_back(kHex[digest[i] >> 4U]);
            hex.push_back(kHex[digest[i] & 0x0FU]);
        }
        return hex;
    }

private:
    std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> m_context;
};

} // namespace

std::string sha256Hex(std::span<const std::uint8_t> bytes) {
    Sha256 h;
    h.update(bytes.data(), bytes.size());
    auto hex = h.finish();
    return hex ? *hex : std::string();
}

Result<std::string> sha256OfFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return fail(ErrorCode::Io, path.string() + ": cannot open for reading");
    }
    Sha256 h;
    std::vector<char> buffer(1 << 16);
    while (in) {
        in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        if (!h.update(buffer.data(), static_cast<std::size_t>(in.gcount()))) {
            return fail(ErrorCode::Io, path.string() + ": SHA-256 failed");
        }
    }
    if (in.bad()) {
        return fail(ErrorCode::Io, path.string() + ": read error");
    }
    return h.finish();
}

} // namespace neurohand::engine::model
