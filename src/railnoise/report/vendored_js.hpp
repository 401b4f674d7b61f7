// SPDX-License-Identifier: GPL-3.0-or-later
// The plotting libraries, embedded into the binary at build time from third_party/vega/
// (vendored_js.cpp.in, see third_party/vega/README.md for versions and licences).
#pragma once

#include <string_view>

namespace railnoise::report {

std::string_view vega_js();
std::string_view vega_lite_js();
std::string_view vega_embed_js();
std::string_view vendored_versions();  // "Vega 6.4.0, Vega-Lite 6.4.3, vega-embed 7.3.0"

}  // namespace railnoise::report
