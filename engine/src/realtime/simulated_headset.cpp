// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/realtime/simulated_headset.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

namespace neurohand::engine {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kBlinkSec = 0.3;
// Gain that brings the three-pole pink-noise filter below to unit RMS for unit white noise.
constexpr double kPinkGain = 0.36;

// Per-electrode weights of each simulated generator (EPOC order, kEpocChannels).
//                              AF3  F7   F3   FC5  T7   P7   O1   O2   P8   T8   FC6  F4   F8   AF4
constexpr double kAlphaW[14] = {0.1, 0.1, 0.1, 0.15, 0.2, 0.6, 1.0,
                                1.0, 0.6, 0.2, 0.15, 0.1, 0.1, 0.1};
constexpr double kMuW[14] = {0.0, 0.2, 0.4, 1.0, 0.7, 0.2, 0.0, 0.0, 0.2, 0.7, 1.0, 0.4, 0.2, 0.0};
constexpr double kMrpW[14] = {0.2, 0.3, 0.7, 1.0, 0.4, 0.1, 0.0, 0.0, 0.1, 0.4, 1.0, 0.7, 0.3, 0.2};
constexpr double kBlinkW[14] = {1.0, 0.5, 0.4, 0.1, 0.0, 0.0, 0.0,
                                0.0, 0.0, 0.0, 0.1, 0.4, 0.5, 1.0};
constexpr double kMuscleW[14] = {0.2, 0.6, 0.1, 0.3, 1.0, 0.2, 0.0,
                                 0.0, 0.2, 1.0, 0.3, 0.1, 0.6, 0.2};
// Left hemisphere (contralateral to the right hand) desynchronises fully, the right one half.
constexpr double kContralateral[14] = {1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.5,
                                       0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5};

Result<double> parseNumber(const SourceOptions& options, const std::string& key, double fallback) {
    const auto it = options.find(key);
    if (it == options.end()) {
        return fallback;
    }
    double value = 0.0;
    const auto& text = it->second;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
        return fail(ErrorCode::InvalidInput,
                    "simulated headset option " + key + "='" + text + "' is not a number");
    }
    return value;
}

} // namespace

Result<SimulatedHeadsetConfig> SimulatedHeadsetConfig::fromOptions(const SourceOptions& options) {
    SimulatedHeadsetConfig config;
    static const std::vector<std::string> kKnown = {"rate", "seed", "speed", "script",
                                                    "rest", "move", "line",  "dc"};
    for (const auto& [key, value] : options) {
        if (std::find(kKnown.begin(), kKnown.end(), key) == kKnown.end()) {
            return fail(ErrorCode::InvalidInput, "simulated headset: unknown option '" + key + "'");
        }
    }
    auto rate = parseNumber(options, "rate", 128.0);
    if (!rate) {
        return std::unexpected(rate.error());
    }
    if (*rate != 128.0 && *rate != 256.0) {
        return fail(ErrorCode::InvalidInput, "simulated headset option rate must be 128 or 256");
    }
    config.sampleRateHz = *rate;
    auto seed = parseNumber(options, "seed", 1.0);
    if (!seed || *seed < 0) {
        return fail(ErrorCode::InvalidInput, "simulated headset option seed must be >= 0");
    }
    config.seed = static_cast<std::uint64_t>(*seed);
    if (const auto it = options.find("speed"); it != options.end()) {
        if (it->second == "max") {
            config.paced = false;
        } else if (it->second == "1") {
            config.paced = true;
        } else {
            return fail(ErrorCode::InvalidInput, "simulated headset option speed must be 1 or max");
        }
    }
    if (const auto it = options.find("script"); it != options.end()) {
        if (it->second == "alternate") {
            config.script = IntentScript::Alternate;
        } else if (it->second == "external") {
            config.script = IntentScript::External;
        } else {
            return fail(ErrorCode::InvalidInput,
                        "simulated headset option script must be external or alternate");
        }
    }
    auto rest = parseNumber(options, "rest", config.restSec);
    auto move = parseNumber(options, "move", config.moveSec);
    auto line = parseNumber(options, "line", config.lineFrequencyHz);
    auto dc = parseNumber(options, "dc", config.dcOffsetUv);
    for (const auto* r : {&rest, &move, &line, &dc}) {
        if (!*r) {
            return std::unexpected(r->error());
        }
    }
    if (*rest <= 0.0 || *move <= 0.0) {
        return fail(ErrorCode::InvalidInput, "simulated headset options rest and move must be > 0");
    }
    if (*line != 50.0 && *line != 60.0) {
        return fail(ErrorCode::InvalidInput, "simulated headset option line must be 50 or 60");
    }
    config.restSec = *rest;
    config.moveSec = *move;
    config.lineFrequencyHz = *line;
    config.dcOffsetUv = *dc;
    return config;
}

SimulatedHeadset::SimulatedHeadset(SimulatedHeadsetConfig config)
    : m_config(config)
    , m_rng(config.seed)
    , m_channels(kEpocChannels.size())
    , m_disconnected(kEpocChannels.size(), false)
    , m_flat(kEpocChannels.size(), false)
    , m_rhythmRng(config.seed ^ 0x9e3779b97f4a7c15ULL) {
    m_info.kind = "simulated";
    m_info.name = "Simulated EPOC+";
    m_info.channelLabels = kEpocChannels;
    m_info.sampleRateHz = m_config.sampleRateHz;
    m_info.capabilities = SourceCapability::ContactQuality | SourceCapability::Battery |
                          SourceCapability::GroundTruth;
    for (auto& channel : m_channels) {
        channel.alphaPhase = kTwoPi * m_uniform(m_rng);
        // Two more draws per electrode, unused since mu and beta come from one generator per
        // hemisphere: they keep every other generator's signal for a seed as it was.
        (void)m_uniform(m_rng);
        (void)m_uniform(m_rng);
        channel.linePhase = 0.0;
    }
}

Result<void> SimulatedHeadset::start() {
    if (m_switchedOff.load()) {
        return fail(ErrorCode::DeviceNotFound, "simulated EPOC+ is switched off");
    }
    m_startTime = std::chrono::steady_clock::now();
    m_running.store(true);
    return {};
}

void SimulatedHeadset::stop() noexcept {
    m_running.store(false);
    const std::lock_guard lock(m_wakeMutex);
    m_wake.notify_all();
}

std::vector<ContactQuality> SimulatedHeadset::contactQuality() const {
    const std::lock_guard lock(m_faultMutex);
    std::vector<ContactQuality> quality(kEpocChannels.size(), ContactQuality::Good);
    for (std::size_t c = 0; c < quality.size(); ++c) {
        if (m_disconnected[c] || m_switchedOff.load()) {
            quality[c] = ContactQuality::None;
        }
    }
    return quality;
}

int SimulatedHeadset::batteryPercent() const {
    if (m_switchedOff.load()) {
        return -1;
    }
    // Starts at 95 % and loses one percent per ten minutes of recording.
    const double minutes = static_cast<double>(m_generated.load()) / m_config.sampleRateHz / 60.0;
    return std::max(5, 95 - static_cast<int>(minutes / 10.0));
}

int SimulatedHeadset::channelIndex(const std::string& label) const {
    const auto it = std::find(kEpocChannels.begin(), kEpocChannels.end(), label);
    return it == kEpocChannels.end() ? -1 : static_cast<int>(it - kEpocChannels.begin());
}

Result<void> SimulatedHeadset::injectDisconnectedElectrode(const std::string& label) {
    const int c = channelIndex(label);
    if (c < 0) {
        return fail(ErrorCode::InvalidInput, "'" + label + "' is not an EPOC+ electrode");
    }
    const std::lock_guard lock(m_faultMutex);
    m_disconnected[static_cast<std::size_t>(c)] = true;
    return {};
}

Result<void> SimulatedHeadset::injectFlatChannel(const std::string& label) {
    const int c = channelIndex(label);
    if (c < 0) {
        return fail(ErrorCode::InvalidInput, "'" + label + "' is not an EPOC+ electrode");
    }
    const std::lock_guard lock(m_faultMutex);
    m_flat[static_cast<std::size_t>(c)] = true;
    return {};
}

void SimulatedHeadset::clearElectrodeFaults() {
    const std::lock_guard lock(m_faultMutex);
    std::fill(m_disconnected.begin(), m_disconnected.end(), false);
    std::fill(m_flat.begin(), m_flat.end(), false);
}

bool SimulatedHeadset::intentAt(double tSec) const {
    if (m_config.script == IntentScript::External) {
        return m_externalIntent.load();
    }
    const double period = m_config.restSec + m_config.moveSec;
    return std::fmod(tSec, period) >= m_config.restSec;
}

Result<std::size_t> SimulatedHeadset::read(SampleBlock& out, std::chrono::milliseconds timeout) {
    out.samplesUv.resize(static_cast<Eigen::Index>(kEpocChannels.size()), 0);
    out.counter.clear();
    out.timestampNs.clear();
    out.events.clear();
    if (m_switchedOff.load()) {
        return fail(ErrorCode::DeviceNotFound, "simulated EPOC+ switched off (no packets)");
    }
    if (!m_running.load()) {
        return fail(ErrorCode::DeviceNotFound, "simulated EPOC+ is not started");
    }
    if (!m_config.paced) {
        generate(m_config.samplesPerReadUnpaced, out);
        return static_cast<std::size_t>(out.sampleCount());
    }
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    const auto samplePeriod = std::chrono::duration<double>(1.0 / m_config.sampleRateHz);
    // At most two seconds per read, so a consumer that stalled gets bounded blocks.
    const auto maxPerRead = static_cast<std::uint64_t>(2.0 * m_config.sampleRateHz);
    while (true) {
        const auto now = std::chrono::steady_clock::now();
        const double elapsed = std::chrono::duration<double>(now - m_startTime).count();
        const auto due = static_cast<std::uint64_t>(elapsed * m_config.sampleRateHz);
        const std::uint64_t generated = m_generated.load();
        if (due > generated && m_stalled.load()) {
            // Nothing reaches the host; the samples of this time are lost.
            m_dropRequest.fetch_add(static_cast<int>(due - generated));
            SampleBlock lost;
            generate(static_cast<std::size_t>(due - generated), lost);
        } else if (due > generated) {
            generate(static_cast<std::size_t>(std::min(due - generated, maxPerRead)), out);
            return static_cast<std::size_t>(out.sampleCount());
        }
        if (now >= deadline) {
            return std::size_t{0};
        }
        const auto nextDue =
            m_startTime + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              samplePeriod * static_cast<double>(generated + 1));
        std::unique_lock lock(m_wakeMutex);
        m_wake.wait_until(lock, std::min(nextDue, deadline),
                          [this] { return !m_running.load() || m_switchedOff.load(); });
        if (!m_running.load()) {
            return fail(ErrorCode::DeviceNotFound, "simulated EPOC+ stopped");
        }
        if (m_switchedOff.load()) {
            return fail(ErrorCode::DeviceNotFound, "simulated EPOC+ switched off (no packets)");
        }
    }
}

void SimulatedHeadset::generate(std::size_t n, SampleBlock& out) {
    const auto channels = static_cast<Eigen::Index>(kEpocChannels.size());
    const double rate = m_config.sampleRateHz;
    const double dt = 1.0 / rate;
    const double erdAlpha = 1.0 - std::exp(-dt / 0.35);
    const double mrpAlpha = 1.0 - std::exp(-dt / 0.6);

    std::vector<bool> disconnected;
    std::vector<bool> flat;
    {
        const std::lock_guard lock(m_faultMutex);
        disconnected = m_disconnected;
        flat = m_flat;
    }

    std::vector<double> column(kEpocChannels.size());
    std::vector<std::vector<double>> kept;
    kept.reserve(n);
    std::vector<std::uint64_t> counters;
    std::vector<std::int64_t> stamps;
    const bool paced = m_config.paced;
    const auto wallNow = std::chrono::steady_clock::now().time_since_epoch();

    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t index = m_generated.load();
        const double t = static_cast<double>(index) * dt;
        const bool intent = intentAt(t);
        if (intent != m_lastIntent || index == 0) {
            out.events.push_back(Event{t, 0.0, intent ? 1 : 0, intent ? "move" : "rest"});
            m_lastIntent = intent;
        }
        m_erdLevel += ((intent ? 1.0 : 0.0) - m_erdLevel) * erdAlpha;
        m_mrpLevel += ((intent ? 1.0 : 0.0) - m_mrpLevel) * mrpAlpha;

        // Every random draw happens on every sample, whatever the settings, so that two
        // headsets with the same seed differ only by the generators that are switched on.
        const double blinkDraw = m_uniform(m_rng);
        const double muscleDraw = m_uniform(m_rng);
        const double muscleLength = m_uniform(m_rng);
        const double muscleWhite = m_gauss(m_rng);
        if (m_blinkLeftSec <= 0.0 && blinkDraw < m_config.blinksPerMinute / 60.0 * dt) {
            m_blinkLeftSec = kBlinkSec;
        }
        if (m_muscleLeftSec <= 0.0 && muscleDraw < m_config.muscleBurstsPerMinute / 60.0 * dt) {
            m_muscleLeftSec = 0.3 + 0.7 * muscleLength;
        }
        const double blink =
            m_blinkLeftSec > 0.0
                ? std::sin(std::numbers::pi * (kBlinkSec - m_blinkLeftSec) / kBlinkSec)
                : 0.0;
        m_blinkLeftSec -= dt;
        double muscle = 0.0;
        if (m_muscleLeftSec > 0.0) {
            // First difference of white noise: energy rising with frequency, like EMG.
            muscle = (muscleWhite - m_muscleState) * 0.7;
            m_muscleLeftSec -= dt;
        }
        m_muscleState = muscleWhite;
        const double common = m_gauss(m_rng);
        const double lineStep = kTwoPi * m_config.lineFrequencyHz * dt;
        for (int h = 0; h < 2; ++h) {
            m_muPhase[h] += kTwoPi * 11.5 * dt + 0.02 * m_gauss(m_rhythmRng);
            m_betaPhase[h] += kTwoPi * 21.0 * dt + 0.02 * m_gauss(m_rhythmRng);
        }

        for (std::size_t c = 0; c < column.size(); ++c) {
            auto& s = m_channels[c];
            // 1/f background: three leaky integrators of white noise (Kellet), partly shared.
            const double white = 0.8 * m_gauss(m_rng) + 0.6 * common;
            s.pink[0] = 0.99765 * s.pink[0] + white * 0.0990460;
            s.pink[1] = 0.96300 * s.pink[1] + white * 0.2965164;
            s.pink[2] = 0.57000 * s.pink[2] + white * 1.0526913;
            const double pink = (s.pink[0] + s.pink[1] + s.pink[2] + white * 0.1848) * kPinkGain;

            const double jitter = 0.02 * m_gauss(m_rng);
            s.alphaPhase += kTwoPi * 10.0 * dt + jitter;
            s.linePhase += lineStep;

            const double sensorimotor = 1.0 - m_config.erdDepth * kContralateral[c] * m_erdLevel;
            double v = m_config.backgroundUv * pink;
            v += m_config.alphaUv * kAlphaW[c] * std::sin(s.alphaPhase);
            const int hemisphere = kContralateral[c] == 1.0 ? 0 : 1;
            v += sensorimotor * kMuW[c] *
                 (m_config.muUv * std::sin(m_muPhase[hemisphere]) +
                  m_config.betaUv * std::sin(m_betaPhase[hemisphere]));
            v -= m_config.mrpUv * kMrpW[c] * m_mrpLevel;
            v += m_config.blinkUv * kBlinkW[c] * blink;
            v += m_config.muscleUv * kMuscleW[c] * muscle;
            v += m_config.lineNoiseUv * std::sin(s.linePhase);
            v += m_config.dcOffsetUv;
            if (disconnected[c]) {
                // A floating electrode: large drift and wide-band noise.
                s.driftUv = std::clamp(s.driftUv + 8.0 * m_gauss(m_rng), -800.0, 800.0);
                v = m_config.dcOffsetUv + s.driftUv + 150.0 * m_gauss(m_rng);
            } else if (flat[c]) {
                v = m_config.dcOffsetUv;
            }
            column[c] = v;
        }

        m_generated.fetch_add(1);
        const std::uint64_t counter = m_counter++;
        if (m_dropRequest.load() > 0) {
            m_dropRequest.fetch_sub(1);
            continue; // lost on the radio link: the counter jumps
        }
        kept.push_back(column);
        counters.push_back(counter);
        if (paced) {
            const auto scheduled = m_startTime.time_since_epoch() +
                                   std::chrono::duration_cast<std::chrono::nanoseconds>(
                                       std::chrono::duration<double>(t + dt));
            stamps.push_back(
                std::chrono::duration_cast<std::chrono::nanoseconds>(scheduled).count());
        } else {
            stamps.push_back(std::chrono::duration_cast<std::chrono::nanoseconds>(wallNow).count());
        }
    }

    out.samplesUv.resize(channels, static_cast<Eigen::Index>(kept.size()));
    for (std::size_t k = 0; k < kept.size(); ++k) {
        for (Eigen::Index c = 0; c < channels; ++c) {
            out.samplesUv(c, static_cast<Eigen::Index>(k)) =
                static_cast<float>(kept[k][static_cast<std::size_t>(c)]);
        }
    }
    out.counter = std::move(counters);
    out.timestampNs = std::move(stamps);
}

} // namespace neurohand::engine
