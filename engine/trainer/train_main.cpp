// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-train: the only program that links libtorch. Exit 0 ok, 1 work failed, 2 bad input.
#include <neurohand/trainer/train_command.h>

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    std::vector<std::string> arguments(argv + 1, argv + argc);
    auto command = neurohand::trainer::parseTrainArguments(arguments);
    if (!command) {
        std::fprintf(stderr, "neurohand-train: %s\n", command.error().detail.c_str());
        return 2;
    }
    if (command->help) {
        std::cout << neurohand::trainer::trainUsage();
        return 0;
    }
    auto ok = neurohand::trainer::runTrainCommand(*command, std::cout, isatty(STDOUT_FILENO) != 0);
    if (!ok) {
        std::cout.flush();
        std::fprintf(stderr, "neurohand-train: %s\n", ok.error().message().c_str());
        return ok.error().code == neurohand::ErrorCode::InvalidInput ||
                       ok.error().code == neurohand::ErrorCode::ModelInvalid
                   ? 2
                   : 1;
    }
    return 0;
}
