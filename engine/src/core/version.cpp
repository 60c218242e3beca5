// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/version.h>
#include <neurohand/engine/version_config.h>

namespace neurohand {

std::string_view versionString() noexcept {
    return NEUROHAND_VERSION_STRING;
}

} // namespace neurohand
