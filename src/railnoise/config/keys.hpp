// SPDX-License-Identifier: GPL-3.0-or-later
// The catalogue of the case format's dotted keys (from the one list of fields, config::visit):
// what kind of value each takes and in which dimension. The sweep uses it to check the keys a
// study varies and to write their values in SI with the unit in the table's header.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "railnoise/config/units.hpp"

namespace railnoise::config {

struct KeyInfo {
  enum class Kind { quantity, optional_quantity, integer, boolean, text, quantity_list, integer_list, table_array };
  std::string key;          // "vehicle.flats[].length": [] for an item of an array of tables
  Kind kind = Kind::quantity;
  units::Dimension dimension;  // quantities and quantity lists
  std::vector<std::string> choices;  // text with a fixed set of values
};

// Every key of the case format, in the order of the reference.
std::vector<KeyInfo> case_keys();

// The key of a dotted path as written in a study or --set ("vehicle.flats[0].length"), or nullopt
// if the case format has no such key.
std::optional<KeyInfo> find_case_key(const std::string& dotted);

// The key with array indices removed: "vehicle.flats[0].length" -> "vehicle.flats[].length".
std::string key_pattern(const std::string& dotted);

}  // namespace railnoise::config
