// The discrepant-truth generator of the synth (discrepant_truth.h): off by default, the same
// seed gives the same truth and another seed another, every draw stays inside its stated spread
// and keeps the friction law valid.
#include "closeloop/discrepant_truth.h"
#include "judder/magic_formula_friction.h"

#include "../judder/judder_test_support.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace closeloop;

TEST(DiscrepantTruth, SeedZeroIsTheBaseline) {
  auto p = judder::testing::parameters();
  const auto q = p;
  const auto rec = DiscrepantTruth({}).apply(p);
  EXPECT_FALSE(rec["active"].get<bool>());
  EXPECT_EQ(p.friction.D, q.friction.D);
  EXPECT_EQ(p.model.k_p, q.model.k_p);
  EXPECT_EQ(p.inertia(), q.inertia());
}

TEST(DiscrepantTruth, TheSameSeedGivesTheSameTruthAndAnotherSeedAnother) {
  DiscrepantTruth::Options o;
  o.seed = 7;
  auto a = judder::testing::parameters(), b = a, c = a;
  const auto ra = DiscrepantTruth(o).apply(a);
  const auto rb = DiscrepantTruth(o).apply(b);
  o.seed = 8;
  const auto rc = DiscrepantTruth(o).apply(c);
  EXPECT_EQ(ra.dump(), rb.dump());
  EXPECT_NE(ra.dump(), rc.dump());
  EXPECT_EQ(a.model.k_hc, b.model.k_hc);
  EXPECT_NE(a.model.k_hc, c.model.k_hc);
}

TEST(DiscrepantTruth, EveryDrawStaysInsideItsSpreadAndTheFrictionLawStaysValid) {
  const auto q = judder::testing::parameters();
  for (unsigned long seed = 1; seed <= 40; ++seed) {
    DiscrepantTruth::Options o;
    o.seed = seed;
    auto p = q;
    const auto rec = DiscrepantTruth(o).apply(p);
    for (const double f : {p.model.k_p / q.model.k_p, p.model.k_hc / q.model.k_hc,
                           p.model.c_hc / q.model.c_hc, p.model.k_pci / q.model.k_pci}) {
      EXPECT_GE(f, 1 - o.stiffness_spread - 1e-12);
      EXPECT_LE(f, 1 + o.stiffness_spread + 1e-12);
    }
    EXPECT_NEAR(p.model.m_pi / q.model.m_pi, 1.0, o.mass_spread + 1e-12);
    EXPECT_NEAR(p.inertia() / q.inertia(), 1.0, o.inertia_spread + 1e-12);
    for (std::size_t i = 0; i < p.friction.D.size(); ++i) {
      EXPECT_NEAR(p.friction.D[i] / q.friction.D[i], 1.0, o.friction_spread + 1e-12);
      EXPECT_LT(p.friction.y_s[i], p.friction.D[i]);
      EXPECT_LE(p.friction.E[i], 1.0);
    }
    const std::string reading = rec["velocity_reading"];
    EXPECT_TRUE(reading == "sliding speed m/s" || reading == "angular speed rad/s" ||
                reading == "vehicle speed m/s")
        << reading;
    const std::string aux = rec["auxiliary_friction"]["mode"];
    EXPECT_TRUE(aux == "on" || aux == "off" || aux == "scaled") << aux;
    EXPECT_NO_THROW(judder::MagicFormulaFriction{p.friction});
  }
}
