#pragma once
// The composed contact laws the kernel tests run through (contact/law_registry.h), each with its
// coefficients for PE-like spheres (E 2e8 Pa, ν 0.4, μ 0.3).

#include <optional>

#include "hotbed/contact/contact_law_builder.h"
#include "hotbed/contact/law_registry.h"

namespace hotbed::test_support {

struct LawNames {
  const char *normal, *damping, *tangential;
};
inline constexpr LawNames kLaws[] = {{"linear", "linear", "linear_history"},
                                     {"linear", "tsuji", "linear_history"},
                                     {"linear", "linear", "mindlin"},
                                     {"linear", "tsuji", "mindlin"},
                                     {"hertz", "tsuji", "mindlin"}};

struct ChosenLaw {
  contact::LawChoice law;
  contact::PairCoefficients coefficients;
};

/// The law of `names` and its coefficients; empty when the registry refuses the names.
inline std::optional<ChosenLaw> chosen_law(const LawNames& names) {
  params::ContactParams p;
  p.normal_model = names.normal;
  p.damping_model = names.damping;
  p.tangential_model = names.tangential;
  ChosenLaw chosen;
  if (!contact::choose_law(p, chosen.law).empty()) return std::nullopt;
  chosen.coefficients = contact::pair_coefficients(p, 2e8, 0.4, 2e8, 0.4, 0.3);
  return chosen;
}

}  // namespace hotbed::test_support
