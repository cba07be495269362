// Fresnel reflectance of the shared model against docs/reference-values.md's values and the
// independent tangent/sine form, and its behaviour at the ends of the range.
#include "model/paper_model.hpp"
#include "support/reference_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vitrail {
namespace {

float F_deg(double deg, float eta = 1.5f) {
  return glsl::fresnel_reflectance(static_cast<float>(std::cos(deg * M_PI / 180)), eta);
}

TEST(Fresnel, ContractReferenceValues) {
  // docs/reference-values.md, eta = 1.5.
  const struct { double deg, F; } ref[] = {{0, .040000},  {30, .041523}, {45, .050240},
                                           {56.31, .073964}, {60, .089187}, {70, .171043},
                                           {80, .387704}, {85, .612800}, {89, .904185}};
  for (const auto& r : ref) EXPECT_NEAR(F_deg(r.deg), r.F, 2e-6) << r.deg << " degrees";
}

TEST(Fresnel, MatchesTangentSineFormEverywhere) {
  for (double eta : {1.0001, 1.33, 1.5, 1.7, 2.4, 4.0})
    for (double deg = 0.5; deg < 89.9; deg += 0.5) {
      const double want = test::reference_fresnel(deg * M_PI / 180, eta);
      // Near eta = 1 at grazing incidence F is ill-conditioned in float: allow 0.1 % there.
      const double tol = eta < 1.01 ? 2e-6 + 1e-3 * want : 2e-6;
      EXPECT_NEAR(F_deg(deg, static_cast<float>(eta)), want, tol) << "eta " << eta << ", " << deg << " degrees";
    }
}

TEST(Fresnel, NoNaNAtNormalAndGrazingIncidence) {
  for (float eta : {1.0f, 1.5f, 4.0f}) {
    const float normal = glsl::fresnel_reflectance(1.0f, eta);
    const float grazing = glsl::fresnel_reflectance(0.0f, eta);
    EXPECT_FALSE(std::isnan(normal));
    EXPECT_FLOAT_EQ(grazing, 1.0f) << "F = 1 at 90 degrees (contract), eta " << eta;
    EXPECT_NEAR(normal, std::pow((eta - 1) / (eta + 1), 2), 1e-7);
  }
}

TEST(Fresnel, NoReflectionWithoutAnInterface) {
  for (double deg = 0; deg < 89; deg += 1) EXPECT_NEAR(F_deg(deg, 1.0f), 0.0, 1e-6) << deg;
}

TEST(Fresnel, StaysInUnitIntervalAndGrowsWithAngle) {
  float prev = 0;
  for (int k = 0; k <= 1000; ++k) {
    const float c = 1.0f - static_cast<float>(k) / 1000.0f; // cos from 1 down to 0
    const float F = glsl::fresnel_reflectance(c, 1.5f);
    EXPECT_GE(F, 0.0f);
    EXPECT_LE(F, 1.0f);
    EXPECT_GE(F, prev - 1e-6f) << "cos " << c;
    prev = F;
  }
}

TEST(Math, Exp2AndLog2AreAccurate) {
  for (float x = -125.0f; x < 127.0f; x += 0.0137f) {
    const double want = std::exp2(static_cast<double>(x));
    EXPECT_NEAR(glsl::exp2(x) / want, 1.0, 3e-7) << x;
  }
  EXPECT_EQ(glsl::exp2(-200.0f), 0.0f);
  for (float x = 1e-30f; x < 1e30f; x *= 1.37f)
    EXPECT_NEAR(glsl::log2(x), std::log2(static_cast<double>(x)), 3e-6 * std::max(1.0, std::fabs(std::log2(static_cast<double>(x))))) << x;
}

} // namespace
} // namespace vitrail
