// SPDX-License-Identifier: GPL-3.0-or-later
// requestRealtimePriority() against the kernel's own answer: what it reports granted is what
// pthread_getschedparam shows, and a refusal leaves the thread's scheduling as it was.
#include <neurohand/engine/thread_priority.h>

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <thread>

using neurohand::engine::RealtimePriority;
using neurohand::engine::requestRealtimePriority;

namespace {

struct Observed {
    RealtimePriority result;
    int policy = -1;
    int priority = -1;
};

// Asks in a fresh thread (the test thread keeps its scheduling) and reads the kernel's answer.
Observed askInNewThread(int priority) {
    Observed o;
    std::thread([&o, priority] {
        o.result = requestRealtimePriority(priority);
        sched_param param{};
        pthread_getschedparam(pthread_self(), &o.policy, &param);
        o.priority = param.sched_priority;
    }).join();
    return o;
}

} // namespace

TEST(RealtimePriority, WhatIsReportedIsWhatTheKernelShows) {
    const Observed o = askInNewThread(5);
    EXPECT_EQ(o.result.priority, 5);
    if (o.result.granted) {
        EXPECT_EQ(o.policy, SCHED_RR);
        EXPECT_EQ(o.priority, 5);
        EXPECT_TRUE(o.result.detail.empty());
    } else {
        EXPECT_EQ(o.policy, SCHED_OTHER);
        EXPECT_NE(o.result.detail.find("LimitRTPRIO=5"), std::string::npos) << o.result.detail;
    }
}

TEST(RealtimePriority, OutOfRangeIsRefusedAndChangesNothing) {
    for (const int priority : {0, -3, 100}) {
        SCOPED_TRACE(priority);
        const Observed o = askInNewThread(priority);
        EXPECT_FALSE(o.result.granted);
        EXPECT_EQ(o.policy, SCHED_OTHER);
        EXPECT_NE(o.result.detail.find("outside 1..99"), std::string::npos) << o.result.detail;
    }
}

TEST(RealtimePriority, AnUnprivilegedProcessWithoutTheLimitIsRefusedWithTheRemedy) {
    if (geteuid() != 0) {
        GTEST_SKIP() << "needs root to drop to an unprivileged user in a child process";
    }
    int pipeFd[2];
    ASSERT_EQ(pipe(pipeFd), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        // The child: no RLIMIT_RTPRIO, then nobody (setuid drops every capability).
        close(pipeFd[0]);
        const rlimit none{0, 0};
        char verdict = 'x';
        if (setrlimit(RLIMIT_RTPRIO, &none) == 0 && setgid(65534) == 0 && setuid(65534) == 0) {
            const Observed o = askInNewThread(10);
            const bool remedy = o.result.detail.find("RLIMIT_RTPRIO 0") != std::string::npos &&
                                o.result.detail.find("LimitRTPRIO=10") != std::string::npos;
            verdict = !o.result.granted && o.policy == SCHED_OTHER && remedy ? 'r' : 'g';
        }
        (void)!write(pipeFd[1], &verdict, 1);
        _exit(0);
    }
    close(pipeFd[1]);
    char verdict = '?';
    ASSERT_EQ(read(pipeFd[0], &verdict, 1), 1);
    close(pipeFd[0]);
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_EQ(verdict, 'r') << "x: could not drop privileges; g: granted or wrong detail";
}
