#pragma once
// The registry of contact sub-models: one row per sub-model, keyed by its keyword (kName), in
// the manner of LAMMPS' granular sub-model table. A case names one normal, one damping and one
// tangential sub-model (contact.normal_model, contact.damping_model, contact.tangential_model);
// choose_law() checks the names and their compatibility once, and with_law() calls a generic
// function with the composed ContactLaw type, so the pair and wall loops are compiled for each
// combination and chosen once per run.
//
// Adding a normal law: write its header (the interface of LinearSpring in
// normal_spring_dashpot.h: kName, spring, force_at, elastic_overlap, collision) and add its type
// to NormalModels below. Damping and tangential sub-models also say kNeedsLinearSpring.

#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "hotbed/contact/contact_law.h"
#include "hotbed/contact/damping_models.h"
#include "hotbed/contact/normal_hertz.h"
#include "hotbed/contact/normal_spring_dashpot.h"
#include "hotbed/contact/tangential_history.h"
#include "hotbed/contact/tangential_mindlin.h"
#include "hotbed/core/error.h"
#include "hotbed/params/case_params.h"

namespace hotbed::contact {

template <typename... T>
struct TypeList {};

// The registry rows.
using NormalModels = TypeList<LinearSpring, HertzSpring>;
using DampingModels = TypeList<LinearDamping, TsujiDamping>;
using TangentialModels = TypeList<LinearHistory, MindlinHistory>;

/// Indices of the chosen sub-models in the three lists.
struct LawChoice {
  int normal = 0;
  int damping = 0;
  int tangential = 0;
  bool operator==(const LawChoice&) const = default;
};

namespace detail {

template <typename... T>
std::vector<std::string_view> names_of(TypeList<T...>) {
  return {T::kName...};
}

template <typename F, typename First, typename... Rest>
decltype(auto) with_type(int index, TypeList<First, Rest...>, F&& f) {
  if constexpr (sizeof...(Rest) == 0) {
    return f(First{});
  } else {
    if (index <= 0) return f(First{});
    return with_type(index - 1, TypeList<Rest...>{}, std::forward<F>(f));
  }
}

inline int index_of(const std::vector<std::string_view>& names, std::string_view name) {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return static_cast<int>(k);
  return -1;
}

inline std::string joined(const std::vector<std::string_view>& names) {
  std::string s;
  for (std::size_t k = 0; k < names.size(); ++k)
    s += (k ? ", \"" : "\"") + std::string(names[k]) + "\"";
  return s;
}

}  // namespace detail

/// The keywords of each sub-model list, in registry order.
inline std::vector<std::string_view> normal_model_names() {
  return detail::names_of(NormalModels{});
}
inline std::vector<std::string_view> damping_model_names() {
  return detail::names_of(DampingModels{});
}
inline std::vector<std::string_view> tangential_model_names() {
  return detail::names_of(TangentialModels{});
}

/// The sub-models the case names, checked once: every unknown keyword and every incompatible
/// combination is an error naming its field. `out` is set only when there is none.
inline std::vector<FieldError> choose_law(const params::ContactParams& p, LawChoice& out) {
  std::vector<FieldError> errors;
  LawChoice c;
  auto pick = [&](const char* field, const std::vector<std::string_view>& names,
                  const std::string& name, int& index) {
    index = detail::index_of(names, name);
    if (index < 0)
      errors.push_back(
          {field, "unknown sub-model \"" + name + "\"; one of " + detail::joined(names)});
  };
  pick("contact.normal_model", normal_model_names(), p.normal_model, c.normal);
  pick("contact.damping_model", damping_model_names(), p.damping_model, c.damping);
  pick("contact.tangential_model", tangential_model_names(), p.tangential_model, c.tangential);
  if (!errors.empty()) return errors;
  const auto needs_linear = [](auto model) { return decltype(model)::kNeedsLinearSpring; };
  const bool linear = detail::with_type(c.normal, NormalModels{}, [](auto normal) {
    return std::is_same_v<decltype(normal), LinearSpring>;
  });
  if (!linear && detail::with_type(c.damping, DampingModels{}, needs_linear))
    errors.push_back({"contact.damping_model", "\"" + p.damping_model +
                                                   "\" derives its dashpot from kn and needs "
                                                   "contact.normal_model \"linear\", got \"" +
                                                   p.normal_model + "\"; use \"tsuji\""});
  if (!linear && detail::with_type(c.tangential, TangentialModels{}, needs_linear))
    errors.push_back({"contact.tangential_model", "\"" + p.tangential_model +
                                                      "\" takes kt as a fraction of kn and needs "
                                                      "contact.normal_model \"linear\", got \"" +
                                                      p.normal_model + "\"; use \"mindlin\""});
  if (errors.empty()) out = c;
  return errors;
}

/// Calls f(ContactLaw<Normal, Damping, Tangential>{}) for the chosen sub-models.
template <typename F>
decltype(auto) with_law(const LawChoice& c, F&& f) {
  return detail::with_type(c.normal, NormalModels{}, [&](auto normal) -> decltype(auto) {
    return detail::with_type(c.damping, DampingModels{}, [&](auto damping) -> decltype(auto) {
      return detail::with_type(
          c.tangential, TangentialModels{}, [&](auto tangential) -> decltype(auto) {
            return f(ContactLaw<decltype(normal), decltype(damping), decltype(tangential)>{});
          });
    });
  });
}

/// The collision numbers of the chosen law's normal sub-model for one contact.
inline CollisionNumbers collision_numbers(const LawChoice& law, const PairCoefficients& c,
                                          const CollisionInput& in) {
  return detail::with_type(law.normal, NormalModels{},
                           [&](auto normal) { return decltype(normal)::collision(c, in); });
}

}  // namespace hotbed::contact
