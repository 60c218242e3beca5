// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzzes the EPOC dongle report pipeline. Byte 0 picks the model (bits 0–2), the rate (bit 3:
// 256 Hz where allowed) and the path (bit 7 set: the rest is taken as plaintext frames and
// encrypted with the derived key first, so the decoder sees meaningful frames; clear: the rest is
// fed as raw ciphertext reports). The rest is cut into reports of 31–34 bytes, so short, long
// and report-id-prefixed reports all occur. Every outcome must be a value or a clean Error.
#include <neurohand/engine/devices/emotiv/epoc_protocol.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

using namespace neurohand::engine::emotiv;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) {
        return 0;
    }
    static constexpr std::array<EpocModel, 6> kModels = {
        EpocModel::EpocConsumer, EpocModel::EpocResearch,    EpocModel::EpocPlusLegacy,
        EpocModel::EpocPlus,     EpocModel::EpocPlusPremium, EpocModel::EpocX};
    const EpocModel model = kModels[(data[0] & 0x07U) % kModels.size()];
    const double rate = ((data[0] & 0x08U) != 0 && !usesFourteenBitFrames(model)) ? 256.0 : 128.0;
    const bool plaintext = (data[0] & 0x80U) != 0;
    auto decoder = EpocDecoder::create("SN20120526998912", model, rate);
    auto cipher = EpocCipher::create(deriveEpocKey("SN20120526998912", model).value(),
                                     model == EpocModel::EpocX ? 0x55 : 0x00);
    if (!decoder || !cipher) {
        __builtin_trap(); // the fixed serial and every model must always work
    }
    std::span<const std::uint8_t> rest(data + 1, size - 1);
    std::size_t chunk = 32;
    while (!rest.empty()) {
        const std::size_t n = std::min(chunk, rest.size());
        const auto report = rest.first(n);
        (void)decodeEpocFrame(report, model);
        if (plaintext && n == kEpocReportBytes) {
            const auto enc = cipher->encrypt(report);
            if (!enc) {
                __builtin_trap();
            }
            (void)decoder->feed(*enc);
        } else {
            (void)decoder->feed(report);
        }
        (void)decoder->contactQuality();
        (void)decoder->batteryPercent();
        rest = rest.subspan(n);
        chunk = 31 + (chunk + n) % 4; // 31..34
    }
    return 0;
}
