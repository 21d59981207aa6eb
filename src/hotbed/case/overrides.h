#pragma once
// `--set path=value` overrides (DESIGN.md §6), applied to a loaded CaseSpec whatever format it
// came from.
//
// The path uses the proto field names (lowerCamel JSON names also work), with list elements by
// index: `gas.inlet_temperature_k=393.15`, `particles.species[1].count=100`. An index one past
// the end appends an element. The value is JSON: a number, true/false, a string (quotes may be
// left out), an enum value by name (its prefix and case may be left out: `gas.drag=
// huilin_gidaspow`), `null` to restore a field's default, or an object or list for a whole
// message or list field (`agglomerates.glue_groups=[{"particle_indices": [0, 1]}]`).

#include <string>
#include <string_view>
#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/v1/case.pb.h"

namespace hotbed::casefile {

/// Applies one `path=value` override. A bad path or value is an Error whose FieldError names
/// the path and quotes the override; `spec` is then unchanged.
Status apply_override(v1::CaseSpec& spec, std::string_view override_text);

/// Applies the overrides in order and reports every bad one at once; `spec` changes only when
/// all of them apply.
Status apply_overrides(v1::CaseSpec& spec, const std::vector<std::string>& overrides);

}  // namespace hotbed::casefile
