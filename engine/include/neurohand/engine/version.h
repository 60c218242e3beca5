// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string_view>

namespace neurohand {

/// The product version, "MAJOR.MINOR.PATCH", from the CMake project version.
[[nodiscard]] std::string_view versionString() noexcept;

} // namespace neurohand
