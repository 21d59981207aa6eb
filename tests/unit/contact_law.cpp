// The composed contact law (contact/law_registry.h): sub-model kernels against their closed
// forms (PHYSICS.md §2, §2a), the registry's names and compatibility rules, the coefficient
// table per material pair, and the time-step limits the validator asks of the law.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <type_traits>

#include "hotbed/contact/contact_law_builder.h"
#include "hotbed/contact/law_registry.h"
#include "hotbed/core/constants.h"
#include "hotbed/params/validate.h"

using namespace hotbed;
using namespace hotbed::contact;

namespace {

PairCoefficients hertz_pair() {
  params::ContactParams p;
  return pair_coefficients(p, 2e8, 0.4, 2e8, 0.4, 0.3);
}

bool has_error(const std::vector<FieldError>& errors, const std::string& field,
               const std::string& part) {
  for (const FieldError& e : errors)
    if (e.field == field && e.message.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(ContactLaw, HertzForceStiffnessAndInverse) {
  const PairCoefficients c = hertz_pair();
  // E* = 1 / (2 (1 − 0.16) / 2e8) = 1.1905e8 Pa.
  EXPECT_NEAR(c.e_star, 2e8 / (2.0 * 0.84), 1.0);
  const double r = 2.5e-4, delta = 2e-6;
  const NormalSpring s = HertzSpring::spring(c, delta, r);
  EXPECT_NEAR(s.force, 4.0 / 3.0 * c.e_star * std::sqrt(r) * std::pow(delta, 1.5), 1e-12);
  EXPECT_NEAR(s.stiffness, 2.0 * c.e_star * std::sqrt(r * delta), 1e-6);
  // S_n is the derivative of f_n.
  const double h = 1e-10;
  EXPECT_NEAR(
      s.stiffness,
      (HertzSpring::force_at(c, delta + h, r) - HertzSpring::force_at(c, delta - h, r)) / (2 * h),
      1e-4 * s.stiffness);
  // With no pull the elastic overlap is the overlap; with a pull it carries f_n − f_pull.
  EXPECT_NEAR(HertzSpring::elastic_overlap(c, delta, 0.0, r), delta, 1e-18);
  const double pulled = HertzSpring::elastic_overlap(c, delta, 0.25 * s.force, r);
  EXPECT_NEAR(HertzSpring::force_at(c, pulled, r), 0.75 * s.force, 1e-12 * s.force);
  EXPECT_EQ(HertzSpring::elastic_overlap(c, delta, 2.0 * s.force, r), 0.0);
}

TEST(ContactLaw, LinearSpringMatchesThePaperLaw) {
  params::ContactParams p;
  const PairCoefficients c = pair_coefficients(p, 2e8, 0.4, 2e8, 0.4, 0.3);
  EXPECT_EQ(LinearSpring::spring(c, 1e-5, 0.0).force, 800.0 * 1e-5);
  EXPECT_EQ(LinearSpring::elastic_overlap(c, 1e-5, 800.0 * 4e-6, 0.0), 1e-5 - 4e-6);
  const double m = 2.4e-7;
  // The per-pair constant of the linear damping is η_n of PHYSICS.md §2 itself.
  EXPECT_NEAR(LinearDamping::pair_constant(c, m),
              2.0 * std::sqrt(m * 800.0) * std::abs(std::log(0.9)) /
                  std::sqrt(kPi * kPi + std::log(0.9) * std::log(0.9)),
              1e-15);
  const CollisionNumbers n = LinearSpring::collision(c, CollisionInput{m, 0.0, 1.0});
  EXPECT_DOUBLE_EQ(n.duration, params::collision_time(800.0, 0.9, m).duration);
  EXPECT_DOUBLE_EQ(n.stability_limit, 2.0 / std::sqrt(800.0 / m));
}

TEST(ContactLaw, TsujiDampingFactor) {
  // 2 √(5/6) |β|, β = ln e / √(ln² e + π²): 0.0612 for e = 0.9, 0 for e = 1.
  const double b = std::log(0.9) / std::sqrt(std::log(0.9) * std::log(0.9) + kPi * kPi);
  EXPECT_NEAR(tsuji_damping_factor(0.9), 2.0 * std::sqrt(5.0 / 6.0) * std::abs(b), 1e-15);
  EXPECT_NEAR(tsuji_damping_factor(0.9), 0.0612, 0.0001);
  EXPECT_EQ(tsuji_damping_factor(1.0), 0.0);
  const PairCoefficients c = hertz_pair();
  const NormalSpring s{1e-3, 400.0};
  EXPECT_NEAR(TsujiDamping::normal(c, s, 2e-7), c.tsuji_damping * std::sqrt(400.0 * 2e-7), 1e-18);
}

TEST(ContactLaw, MindlinStiffnessIncrementAndCoulombCap) {
  const PairCoefficients c = hertz_pair();
  // G* = 1 / (2 · 2 (2 − 0.4)(1 + 0.4) / 2e8).
  EXPECT_NEAR(c.g_star, 2e8 / (4.0 * 1.6 * 1.4), 1.0);
  const double r = 2.5e-4, delta = 2e-6;
  const double s_t = MindlinHistory::stiffness(c, delta, r);
  EXPECT_NEAR(s_t, 8.0 * c.g_star * std::sqrt(r * delta), 1e-6);
  // Sticking: the stored force grows by −S_t v_t Δt; the returned force adds the dashpot.
  Vec3 stored = Vec3::Zero();
  const Vec3 v_t(0.01, 0, 0);
  const Vec3 f = MindlinHistory::force(s_t, 1e-4, 1.0, v_t, 1e-6, stored);
  EXPECT_NEAR(stored.x(), -s_t * 0.01 * 1e-6, 1e-18);
  EXPECT_NEAR(f.x(), stored.x() - 1e-4 * 0.01, 1e-18);
  // Sliding: capped at μ f_n along the stored direction, without dashpot.
  Vec3 big(0, -2.0, 0);
  const Vec3 g = MindlinHistory::force(s_t, 1e-4, 0.5, Vec3(0, 0.1, 0), 1e-6, big);
  EXPECT_NEAR(g.norm(), 0.5, 1e-15);
  EXPECT_LT(g.y(), 0.0) << "opposes the motion";
  EXPECT_NEAR(big.norm(), 0.5, 1e-15);
}

TEST(ContactLaw, RegistryNamesEveryModelAndDispatchesTheChosenOne) {
  EXPECT_EQ(normal_model_names(), (std::vector<std::string_view>{"linear", "hertz"}));
  EXPECT_EQ(damping_model_names(), (std::vector<std::string_view>{"linear", "tsuji"}));
  EXPECT_EQ(tangential_model_names(), (std::vector<std::string_view>{"linear_history", "mindlin"}));
  params::ContactParams p;
  LawChoice law{-1, -1, -1};
  EXPECT_TRUE(choose_law(p, law).empty());
  EXPECT_EQ(law, (LawChoice{0, 0, 0}));
  with_law(law, [](auto chosen) {
    EXPECT_TRUE(
        (std::is_same_v<decltype(chosen), ContactLaw<LinearSpring, LinearDamping, LinearHistory>>));
  });
  p.normal_model = "hertz";
  p.damping_model = "tsuji";
  p.tangential_model = "mindlin";
  EXPECT_TRUE(choose_law(p, law).empty());
  with_law(law, [](auto chosen) {
    EXPECT_TRUE(
        (std::is_same_v<decltype(chosen), ContactLaw<HertzSpring, TsujiDamping, MindlinHistory>>));
  });
}

TEST(ContactLaw, UnknownAndIncompatibleSubModelsAreRefusedWithTheField) {
  params::ContactParams p;
  LawChoice law;
  p.normal_model = "hertzian";
  auto errors = choose_law(p, law);
  EXPECT_TRUE(has_error(errors, "contact.normal_model", "unknown sub-model \"hertzian\""));
  EXPECT_TRUE(has_error(errors, "contact.normal_model", "\"linear\", \"hertz\""));
  p.normal_model = "hertz";  // with the linear damping and tangential defaults
  errors = choose_law(p, law);
  EXPECT_TRUE(has_error(errors, "contact.damping_model", "needs contact.normal_model \"linear\""));
  EXPECT_TRUE(
      has_error(errors, "contact.tangential_model", "needs contact.normal_model \"linear\""));
  // The linear spring takes either damping and either tangential model.
  p.normal_model = "linear";
  p.damping_model = "tsuji";
  p.tangential_model = "mindlin";
  EXPECT_TRUE(choose_law(p, law).empty());
}

TEST(ContactLaw, CoefficientsPerMaterialPairAndWall) {
  params::ContactParams p;
  p.wall_friction = 0.1;
  std::vector<params::MaterialParams> m(2);
  m[1].youngs_modulus = 1e9;
  m[1].poisson_ratio = 0.3;
  p.wall_youngs_modulus = 7e10;
  const CoefficientTable t = make_coefficients(p, m);
  ASSERT_EQ(t.materials(), 2);
  EXPECT_NEAR(t.pair(0, 0).e_star, effective_youngs_modulus(2e8, 0.4, 2e8, 0.4), 1e-6);
  EXPECT_NEAR(t.pair(0, 1).e_star, effective_youngs_modulus(2e8, 0.4, 1e9, 0.3), 1e-6);
  EXPECT_EQ(t.pair(1, 0).e_star, t.pair(0, 1).e_star);
  EXPECT_NEAR(t.pair(1, 1).g_star, effective_shear_modulus(1e9, 0.3, 1e9, 0.3), 1e-6);
  // The wall's ν defaults to the sphere's own; its E is the given one.
  EXPECT_NEAR(t.wall(1).e_star, effective_youngs_modulus(1e9, 0.3, 7e10, 0.3), 1e-6);
  EXPECT_EQ(t.wall(0).friction, 0.1);
  EXPECT_EQ(t.pair(0, 1).friction, 0.3);
  EXPECT_EQ(t.pair(0, 1).kn, 800.0);
}

TEST(ContactLaw, ValidatorAsksTheLawForTheStepLimit) {
  params::CaseParams p;  // the paper bed: the 0.8 mm spheres are the lightest
  p.insertion.species = {params::SpeciesParams{2500, 1.0e-3, 0, 368.15},
                         params::SpeciesParams{2500, 0.8e-3, 0, 368.15}};
  p.contact.normal_model = "hertz";
  p.contact.damping_model = "tsuji";
  p.contact.tangential_model = "mindlin";
  const params::MaterialParams& m = p.materials[0];
  const double g = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
  const double limit = 0.2 * rayleigh_time(0.4e-3, m.density, g, m.poisson_ratio);
  EXPECT_NEAR(limit, 1e-6, 0.1e-6) << "0.2 T_R of a 0.8 mm PE sphere";
  p.numerics.dem_time_step = 1.01 * limit;
  p.numerics.cfd_time_step = 100 * p.numerics.dem_time_step;
  auto r = params::validate(p);
  EXPECT_TRUE(has_error(r.errors, "numerics.dem_time_step_s", "0.2 of the Rayleigh time"));
  p.numerics.dem_time_step = 0.99 * limit;
  p.numerics.cfd_time_step = 100 * p.numerics.dem_time_step;
  r = params::validate(p);
  EXPECT_FALSE(has_error(r.errors, "numerics.dem_time_step_s", "")) << "below 0.2 T_R";
  // At 1 m/s two 0.8 mm spheres touch for about 1.6e-5 s: 0.99 T_R/5 resolves it in < 20 steps.
  EXPECT_TRUE(has_error(r.warnings, "numerics.dem_time_step_s", "shortest collision"));
  p.contact.damping_model = "linear";
  r = params::validate(p);
  EXPECT_TRUE(has_error(r.errors, "contact.damping_model", "needs contact.normal_model"));
}
