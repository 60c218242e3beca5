// SPDX-License-Identifier: GPL-3.0-or-later
// The portable firmware core, compiled into the sketch from the engine sources themselves (not a
// copy): build.sh passes -I<repo> -I<repo>/engine/include. These are exactly the files the host
// library neurohand_exo, the simulated exoskeleton and the tests build.
#include "engine/src/exo/crc16.cpp"
#include "engine/src/exo/firmware_core.cpp"
#include "engine/src/exo/frame.cpp"
#include "engine/src/exo/protocol.cpp"
