#pragma once
// What the sphere–sphere loop calls besides the contact law (in the manner of LAMMPS' fix
// hooks): one hook set per kind of step, chosen once per step, so the loop has no flags.
//   on_contact(entry, i, j, δ, τ, c, R*)  each step a pair touches, τ [s] of it in contact (the
//                                         step, or its share after the contact began); returns
//                                         an extra pull [N] along the normal (towards j), 0
//                                         without bridges
//   on_open(entry, i, j, c, R*, τ)        once when a touching pair separates (not within a
//                                         body), τ [s] of the step still in contact
// The shares come from contact/contact_timing.h, so contact times are physical times.
// NoContactEvents: forces of the current positions only (before the first step);
// ContactTimeEvents: a real step without bridges — records the durations of the contacts
// that ended (Fig. 6); BridgeEvents<Normal>: a real step with bridges — also grows the necks,
// pulls, and judges (sinter or break) with the law's normal sub-model.

#include <cstdint>
#include <vector>

#include "hotbed/bridges/bridge_lifecycle.h"
#include "hotbed/contact/pair_coefficients.h"
#include "hotbed/contact/pair_history.h"
#include "hotbed/particles/particle_store.h"
#include "hotbed/sim/bridge_contacts.h"

namespace hotbed::sim {

/// What one range of the pair loop saw in a step, handed to the state in range order.
struct ContactEvents {
  std::vector<double> ended;               ///< durations [s] of the contacts that ended
  std::vector<bridges::Judgement> judged;  ///< bridges judged
  std::vector<SinterEvent> sinters;        ///< pairs to merge after the step
  void clear() {
    ended.clear();
    judged.clear();
    sinters.clear();
  }
};

struct NoContactEvents {
  static constexpr bool kPulls = false;  ///< on_contact always returns 0
  double on_contact(contact::PairHistory&, std::int64_t, int, int, double, double,
                    const contact::PairCoefficients&, double) {
    return 0.0;
  }
  void on_open(contact::PairHistory&, std::int64_t, int, int, const contact::PairCoefficients&,
               double, double) {}
};

struct ContactTimeEvents {
  static constexpr bool kPulls = false;
  ContactEvents& events;
  double on_contact(contact::PairHistory&, std::int64_t, int, int, double, double,
                    const contact::PairCoefficients&, double) {
    return 0.0;
  }
  void on_open(contact::PairHistory& h, std::int64_t k, int, int, const contact::PairCoefficients&,
               double, double time_in_contact) {
    events.ended.push_back(h.contact_time[k] + time_in_contact);
  }
};

template <typename Normal>
struct BridgeEvents {
  static constexpr bool kPulls = true;
  ContactEvents& events;
  const BridgeContacts& bridges;
  const particles::ParticleStore& p;

  double on_contact(contact::PairHistory& h, std::int64_t k, int i, int j, double overlap,
                    double time_in_contact, const contact::PairCoefficients& c, double r_eff) {
    const double pull =
        bridges.in_contact<Normal>(h, k, p, i, j, overlap, time_in_contact, c, r_eff);
    if (bridges.continuous()) {
      const bridges::Judgement now =
          bridges.during_contact<Normal>(h, k, p, i, j, overlap, c, r_eff);
      if (now.outcome == bridges::BridgeOutcome::kSinter) {
        events.judged.push_back(now);
        events.sinters.push_back({i, j});
      }
    }
    return pull;
  }
  // The overlap returned to zero: sinter or break.
  void on_open(contact::PairHistory& h, std::int64_t k, int i, int j,
               const contact::PairCoefficients& c, double r_eff, double time_in_contact) {
    events.ended.push_back(h.contact_time[k] + time_in_contact);
    const bridges::Judgement judgement =
        bridges.at_separation<Normal>(h, k, p, i, j, c, r_eff, time_in_contact);
    if (judgement.outcome != bridges::BridgeOutcome::kNone) events.judged.push_back(judgement);
    if (judgement.outcome == bridges::BridgeOutcome::kSinter) events.sinters.push_back({i, j});
  }
};

}  // namespace hotbed::sim
