// The glass slab of the physical model (lib/model/physical_model.glsl), as the renderer runs
// it, against reference values (docs/reference-values.md) and double-precision evaluations
// written here: Fresnel in the tangent/sine form, the slab summed bounce by bounce.
#include "model/physical_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

namespace vitrail {
namespace {

constexpr double pi = 3.14159265358979323846;
double rad(double d) { return d * pi / 180.0; }

// Fresnel per polarisation, tangent/sine form (0/0 at normal incidence: its limit there).
void reference_rs_rp(double t1, double eta, double& rs, double& rp) {
  if (t1 < 1e-9) {
    rs = rp = std::pow((eta - 1) / (eta + 1), 2);
    return;
  }
  const double t2 = std::asin(std::sin(t1) / eta);
  rs = std::pow(std::sin(t1 - t2) / std::sin(t1 + t2), 2);
  rp = std::pow(std::tan(t1 - t2) / std::tan(t1 + t2), 2);
}

TEST(SlabOptics, ClearGlassAtNormalIncidenceTransmits923077) {
  const glsl::vec2 R = glsl::fresnel_sp(1.0f, 1.5f);
  EXPECT_NEAR(R.x, 0.04, 1e-7);
  EXPECT_NEAR(R.y, 0.04, 1e-7);
  const float T = 0.5f * (glsl::slab_transmittance(R.x, 1.0f) + glsl::slab_transmittance(R.y, 1.0f));
  EXPECT_NEAR(T, 2 * 1.5 / (1.5 * 1.5 + 1), 1e-6); // 2 eta / (eta^2 + 1)
  EXPECT_NEAR(T, 0.923077, 1e-6);
}

TEST(SlabOptics, PolarisedFresnelMatchesTheTangentSineForm) {
  for (double eta : {1.2, 1.5, 1.9})
    for (double deg = 0; deg < 89.9; deg += 2.5) {
      double rs, rp;
      reference_rs_rp(rad(deg), eta, rs, rp);
      const glsl::vec2 R = glsl::fresnel_sp(static_cast<float>(std::cos(rad(deg))), static_cast<float>(eta));
      EXPECT_NEAR(R.x, rs, 2e-6) << deg << " deg, eta " << eta;
      EXPECT_NEAR(R.y, rp, 2e-6) << deg << " deg, eta " << eta;
    }
  // Brewster's angle: the p polarisation is not reflected at all.
  const glsl::vec2 B = glsl::fresnel_sp(static_cast<float>(std::cos(std::atan(1.5))), 1.5f);
  EXPECT_NEAR(B.y, 0.0, 1e-7);
  EXPECT_NEAR(0.5 * (B.x + B.y), 0.073964, 1e-6);
  // Grazing incidence reflects everything, for both.
  const glsl::vec2 G = glsl::fresnel_sp(0.0f, 1.5f);
  EXPECT_EQ(G.x, 1.0f);
  EXPECT_EQ(G.y, 1.0f);
}

// A slab summed bounce by bounce, in double precision: the light crosses the first face
// (1 - R), the glass (tau), the second face (1 - R); each further pass through costs two
// internal reflections and two crossings, (R tau)^2.  What goes back out of the first face:
// R, plus every pass that returns through it.
struct BounceSum {
  double T = 0, R = 0;
};
BounceSum slab_by_bounces(double R, double tau) {
  BounceSum s;
  s.R = R;
  double through = (1 - R) * tau * (1 - R), back = (1 - R) * tau * R * tau * (1 - R);
  for (int k = 0; k < 2000 && (through > 1e-18 || back > 1e-18); ++k) {
    s.T += through;
    s.R += back;
    through *= R * R * tau * tau;
    back *= R * R * tau * tau;
  }
  return s;
}

// No energy is created at any angle, index and absorption, by what the renderer runs: its
// Fresnel terms (glsl::fresnel_sp, cosine form) and its slab (glsl::slab_transmittance, and
// band_transmittance, which averages the two polarisations) transmit, per polarisation and
// for unpolarised light, what the bounce-by-bounce sum transmits; and that plus what the slab
// reflects is at most what arrives, exactly all of it for clear glass.
TEST(SlabOptics, NoEnergyIsCreatedAtAnyAngle) {
  for (double eta : {1.05, 1.5, 2.4})
    for (double tau : {1.0, 0.9, 0.5, 0.05})
      for (double deg = 0; deg <= 90.0; deg += 0.5) {
        const float cos1 = static_cast<float>(std::cos(rad(deg)));
        const glsl::vec2 R = glsl::fresnel_sp(cos1, static_cast<float>(eta));
        double rs, rp;
        reference_rs_rp(rad(std::min(deg, 89.9999)), eta, rs, rp);
        double unpolarised_T = 0, unpolarised_R = 0;
        for (const auto& [mine, ref] : {std::pair<float, double>{R.x, rs}, std::pair<float, double>{R.y, rp}}) {
          const float got = glsl::slab_transmittance(mine, static_cast<float>(tau));
          const BounceSum want = slab_by_bounces(mine, tau);
          EXPECT_NEAR(got, want.T, 2e-6) << deg << " deg, eta " << eta << ", tau " << tau;
          EXPECT_LE(got + want.R, 1.0 + 2e-6) << deg << " deg, eta " << eta << ", tau " << tau;
          if (tau == 1.0) {
            EXPECT_NEAR(got + want.R, 1.0, 2e-6) << deg << " deg: clear glass loses nothing";
          }
          if (deg < 89.5) {
            EXPECT_NEAR(got, slab_by_bounces(ref, tau).T, 5e-6) << deg << " deg against the tangent/sine form";
          }
          unpolarised_T += 0.5 * got;
          unpolarised_R += 0.5 * want.R;
        }
        // band_transmittance at k = 1, for a glass whose spectrum is flat at tau: a constant
        // sigmoid polynomial x with s(x) = tau.
        if (tau < 1.0) {
          const double x = (2 * tau - 1) / (2 * std::sqrt(tau * (1 - tau)));
          const float band = glsl::band_transmittance(glsl::vec3(0.0f, 0.0f, static_cast<float>(x)), 0.5f, 1.0f, R);
          EXPECT_NEAR(band, unpolarised_T, 2e-5) << deg << " deg, eta " << eta << ", tau " << tau;
          EXPECT_LE(band + unpolarised_R, 1.0 + 2e-5);
        }
      }
}

// The diffusing surface's lobe, integrated over the room-side hemisphere with the cosine, is
// pi (the unit in which a white diffuser shows E) for light along the normal and never more:
// the glass sends out what it lets through, whatever the light's direction, the diffusion
// and the exponent.
TEST(SlabOptics, TransmissionLobeIsEnergyConserving) {
  const int n_theta = 400, n_phi = 400;
  for (double n : {1.0, 20.0, 200.0})
    for (double diffusion : {0.0, 0.5, 1.0})
      for (double light_deg : {0.0, 30.0, 60.0, 85.0}) {
        const glsl::vec3 L(static_cast<float>(std::sin(rad(light_deg))), 0.0f,
                           static_cast<float>(-std::cos(rad(light_deg))));
        double sum = 0;
        for (int i = 0; i < n_theta; ++i) {
          const double th = (i + 0.5) * (pi / 2) / n_theta;
          for (int j = 0; j < n_phi; ++j) {
            const double ph = (j + 0.5) * 2 * pi / n_phi;
            const glsl::vec3 V(static_cast<float>(std::sin(th) * std::cos(ph)),
                               static_cast<float>(std::sin(th) * std::sin(ph)), static_cast<float>(std::cos(th)));
            sum += glsl::transmission_lobe(V, L, static_cast<float>(diffusion), static_cast<float>(n)) * std::cos(th) *
                   std::sin(th) * (pi / 2 / n_theta) * (2 * pi / n_phi);
          }
        }
        EXPECT_LE(sum / pi, 1.0 + 2e-3) << "n " << n << ", diffusion " << diffusion << ", light " << light_deg;
        // Light arriving along the normal: exactly all of it, whatever the lobe (n = 200 is
        // too narrow for this grid to integrate to 2e-3).
        if (light_deg == 0.0 && (n < 100 || diffusion == 1.0)) {
          EXPECT_NEAR(sum / pi, 1.0, 2e-3) << "n " << n << ", diffusion " << diffusion;
        }
      }
}

TEST(SlabOptics, SigmoidStaysStrictlyInsideZeroOne) {
  for (float x : {-1e6f, -1e3f, -30.0f, -1.0f, 0.0f, 1.0f, 30.0f, 1e3f}) {
    const float T = glsl::sigmoid_transmittance(glsl::vec3(0.0f, 0.0f, x), 0.5f);
    EXPECT_GT(T, 0.0f) << x;
    EXPECT_LE(T, 1.0f) << x;
    EXPECT_TRUE(std::isfinite(glsl::log2(T))) << x;
    const double want = 0.5 + x / (2 * std::sqrt(1.0 + double(x) * x));
    if (x > -100) {
      EXPECT_NEAR(T, want, 1e-6 * std::max(1.0, std::fabs(want)));
    }
  }
  // Far negative: the stable form keeps the tiny value accurate (relative), not 0.
  const double x = -1e3;
  const double want = 1.0 / (2 * std::sqrt(1 + x * x) * (std::sqrt(1 + x * x) - x));
  EXPECT_NEAR(glsl::sigmoid_transmittance(glsl::vec3(0.0f, 0.0f, -1e3f), 0.5f) / want, 1.0, 1e-5);
}

} // namespace
} // namespace vitrail
