// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/thread_priority.h>

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>

#include <cstring>

namespace neurohand::engine {

RealtimePriority requestRealtimePriority(int priority) {
    RealtimePriority out;
    out.priority = priority;
    if (priority < kMinRealtimePriority || priority > kMaxRealtimePriority) {
        out.detail = "real-time priority " + std::to_string(priority) + " is outside " +
                     std::to_string(kMinRealtimePriority) + ".." +
                     std::to_string(kMaxRealtimePriority);
        return out;
    }
    sched_param param{};
    param.sched_priority = priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_RR, &param);
    if (rc == 0) {
        out.granted = true;
        return out;
    }
    rlimit limit{};
    const bool haveLimit = getrlimit(RLIMIT_RTPRIO, &limit) == 0;
    out.detail = "SCHED_RR priority " + std::to_string(priority) + " refused (" +
                 std::strerror(rc) + "; RLIMIT_RTPRIO " +
                 (haveLimit ? (limit.rlim_cur == RLIM_INFINITY ? std::string("unlimited")
                                                               : std::to_string(limit.rlim_cur))
                            : std::string("unknown")) +
                 "): grant it with LimitRTPRIO=" + std::to_string(priority) +
                 " in the systemd unit, an 'rtprio' line in /etc/security/limits.conf, or "
                 "CAP_SYS_NICE";
    return out;
}

} // namespace neurohand::engine
