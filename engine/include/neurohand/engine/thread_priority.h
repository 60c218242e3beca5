// SPDX-License-Identifier: GPL-3.0-or-later
// Real-time scheduling for the threads whose lateness a patient would feel: the exoskeleton
// link's heartbeat (the device's 250-ms watchdog relaxes the hand when it is late).
#pragma once

#include <string>

namespace neurohand::engine {

/// What the kernel granted the calling thread.
struct RealtimePriority {
    bool granted = false; ///< the thread now runs under SCHED_RR at `priority`
    int priority = 0;     ///< the SCHED_RR priority asked for
    std::string detail;   ///< when refused: why, and how a station grants it
};

/// The SCHED_RR priority a therapy session asks for its hand link thread, and the station
/// self-test for its probe of that thread (SessionDevices::linkRealtimePriority).
inline constexpr int kLinkRealtimePriority = 10;

/// Lowest and highest priority requestRealtimePriority() accepts (Linux SCHED_RR: 1..99).
inline constexpr int kMinRealtimePriority = 1;
inline constexpr int kMaxRealtimePriority = 99;

/// Puts the calling thread under SCHED_RR at `priority`, so that decoding, drawing and the
/// records on the same cores cannot delay it (an event-driven thread that sleeps between
/// timer ticks; Linux still keeps 5 % of every second for normal threads). An unprivileged
/// process needs RLIMIT_RTPRIO >= priority (systemd LimitRTPRIO=, /etc/security/limits.conf
/// rtprio) or CAP_SYS_NICE. On refusal the thread keeps its scheduling and `detail` says why;
/// a priority outside kMinRealtimePriority..kMaxRealtimePriority is refused the same way.
/// Never throws; any thread.
[[nodiscard]] RealtimePriority requestRealtimePriority(int priority);

} // namespace neurohand::engine
