// The contact law in case files: the sub-model keywords and the Hertz–Mindlin constants read
// from JSON, defaults that keep the paper's linear law, range errors named by field, and a
// case naming an unknown or incompatible sub-model refused with the field named.
#include <gtest/gtest.h>

#include <string>

#include "hotbed/case/case_json.h"
#include "hotbed/case/case_loader.h"
#include "hotbed/case/to_params.h"

namespace hotbed::casefile {
namespace {

v1::CaseSpec json_case(const std::string& text) {
  auto spec = parse_case(text, CaseFormat::kJson);
  EXPECT_TRUE(spec) << spec.error().to_string();
  return spec ? *spec : v1::CaseSpec{};
}

bool names(const std::vector<FieldError>& errors, const std::string& field,
           const std::string& part) {
  for (const FieldError& e : errors)
    if (e.field == field && e.message.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(CaseContactLaw, DefaultsAreThePaperLinearLaw) {
  const auto p = to_params(json_case(R"({"particles": {"species": [{"count": 4}]}})"), {});
  ASSERT_TRUE(p) << p.error().to_string();
  EXPECT_EQ(p->contact.normal_model, "linear");
  EXPECT_EQ(p->contact.damping_model, "linear");
  EXPECT_EQ(p->contact.tangential_model, "linear_history");
  EXPECT_FALSE(p->contact.wall_youngs_modulus.has_value());
  EXPECT_DOUBLE_EQ(p->materials[0].youngs_modulus, 2e8);
  EXPECT_DOUBLE_EQ(p->materials[0].poisson_ratio, 0.4);
}

TEST(CaseContactLaw, HertzMindlinIsReadFromTheCase) {
  const auto p = to_params(json_case(R"({
      "materials": [{"youngs_modulus_pa": 1e9, "poisson_ratio": 0.35}],
      "particles": {"species": [{"count": 4}]},
      "contact": {"normal_model": "hertz", "damping_model": "tsuji",
                  "tangential_model": "mindlin", "wall_youngs_modulus_pa": 7e10,
                  "wall_poisson_ratio": 0.22, "expected_impact_speed_m_per_s": 0.5}})"),
                           {});
  ASSERT_TRUE(p) << p.error().to_string();
  EXPECT_EQ(p->contact.normal_model, "hertz");
  EXPECT_EQ(p->contact.damping_model, "tsuji");
  EXPECT_EQ(p->contact.tangential_model, "mindlin");
  EXPECT_DOUBLE_EQ(*p->contact.wall_youngs_modulus, 7e10);
  EXPECT_DOUBLE_EQ(*p->contact.wall_poisson_ratio, 0.22);
  EXPECT_DOUBLE_EQ(p->contact.expected_impact_speed, 0.5);
  EXPECT_DOUBLE_EQ(p->materials[0].youngs_modulus, 1e9);
  EXPECT_DOUBLE_EQ(p->materials[0].poisson_ratio, 0.35);
  // Written back to a case and read again, the law is the same.
  const auto again = to_params(to_spec(*p), {});
  ASSERT_TRUE(again) << again.error().to_string();
  EXPECT_EQ(again->contact.normal_model, "hertz");
  EXPECT_DOUBLE_EQ(*again->contact.wall_youngs_modulus, 7e10);
  EXPECT_DOUBLE_EQ(again->materials[0].poisson_ratio, 0.35);
}

TEST(CaseContactLaw, ElasticConstantsOutOfRangeAreRefusedWithTheField) {
  const auto p = to_params(json_case(R"({
      "materials": [{"youngs_modulus_pa": -1, "poisson_ratio": 0.5}],
      "particles": {"species": [{"count": 4}]},
      "contact": {"wall_youngs_modulus_pa": 0, "wall_poisson_ratio": -1,
                  "expected_impact_speed_m_per_s": 0}})"),
                           {});
  ASSERT_FALSE(p);
  const auto& f = p.error().fields;
  EXPECT_TRUE(names(f, "materials[0].youngs_modulus_pa", "-1"));
  EXPECT_TRUE(names(f, "materials[0].poisson_ratio", "0.5"));
  EXPECT_TRUE(names(f, "contact.wall_youngs_modulus_pa", "0"));
  EXPECT_TRUE(names(f, "contact.wall_poisson_ratio", "-1"));
  EXPECT_TRUE(names(f, "contact.expected_impact_speed_m_per_s", "0"));
}

TEST(CaseContactLaw, UnknownOrIncompatibleSubModelsAreRefused) {
  auto p = to_params(json_case(R"({"particles": {"species": [{"count": 4}]},
                                   "contact": {"tangential_model": "mindlinn"}})"),
                     {});
  ASSERT_FALSE(p);
  EXPECT_TRUE(
      names(p.error().fields, "contact.tangential_model", "unknown sub-model \"mindlinn\""));
  p = to_params(json_case(R"({"particles": {"species": [{"count": 4}]},
                              "contact": {"normal_model": "hertz"}})"),
                {});
  ASSERT_FALSE(p);
  EXPECT_TRUE(names(p.error().fields, "contact.damping_model", "use \"tsuji\""));
  EXPECT_TRUE(names(p.error().fields, "contact.tangential_model", "use \"mindlin\""));
}

}  // namespace hotbed::casefile
