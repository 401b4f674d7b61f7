// SPDX-License-Identifier: GPL-3.0-or-later
// Unit parser: the case-file examples, SI prefixes, powers, and the error messages.
#include "railnoise/config/units.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>


namespace u = railnoise::units;

namespace {

struct Expect {
  const char* text;
  double si;
  u::Dimension dim;
};

// Parses text, expecting success; returns the quantity.
u::ParsedQuantity ok(const std::string& text) {
  std::string err;
  auto q = u::parse_quantity(text, &err);
  EXPECT_TRUE(q.has_value()) << "\"" << text << "\": " << err;
  return q.value_or(u::ParsedQuantity{std::nan(""), {99, 99, 99}});
}

// Parses text, expecting failure; returns the message.
std::string fails(const std::string& text) {
  std::string err;
  auto q = u::parse_quantity(text, &err);
  EXPECT_FALSE(q.has_value()) << "\"" << text << "\" should be rejected, gave " << q->value_in_si;
  EXPECT_FALSE(err.empty()) << text;
  return err;
}

std::string fails_as(const std::string& text, u::Dimension d) {
  std::string err;
  auto v = u::parse_as(text, d, &err);
  EXPECT_FALSE(v.has_value()) << "\"" << text << "\" should be rejected, gave " << *v;
  return err;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST(Units, BriefExamples) {
  const std::vector<Expect> cases{
      {"100 km/h", 250.0 / 9.0, u::kSpeed},
      {"1300 MN/m", 1.3e9, u::kStiffness},
      {"45000 N s/m", 45000.0, u::kDamping},
      {"45 kN s/m", 45000.0, u::kDamping},
      {"45000 N*s/m", 45000.0, u::kDamping},
      {"45000 N\u00B7s/m", 45000.0, u::kDamping},  // middle dot
      {"45000 N\u22C5s/m", 45000.0, u::kDamping},  // dot operator
      {"45000 N s / m", 45000.0, u::kDamping},
      {"6 mm", 0.006, u::kLength},
      {"8000 kg", 8000.0, u::kMass},
      {"10 t", 10000.0, u::kMass},
      {"10 kHz", 1e4, u::kFrequency},
      {"210 GPa", 210e9, u::kPressure},
      {"7800 kg/m^3", 7800.0, u::kDensity},
      {"7800 kg/m\u00B3", 7800.0, u::kDensity},  // superscript three
      {"7800 kg/m3", 7800.0, u::kDensity},
      {"6.977e-3 m^2", 6.977e-3, u::kArea},
      {"6.977e-3 m\u00B2", 6.977e-3, u::kArea},
      {"2.3379e-5 m^4", 2.3379e-5, u::kSecondMomentOfArea},
      {"9.41e10 N/m^1.5", 9.41e10, u::kHertzConstant},
      {"10 us", 1e-5, u::kTime},
      {"10 \u00B5s", 1e-5, u::kTime},  // micro sign
      {"10 \u03BCs", 1e-5, u::kTime},  // Greek mu
      {"30 deg", std::numbers::pi / 6.0, u::kAngle},
      {"30\u00B0", std::numbers::pi / 6.0, u::kAngle},
      {"0.5 rad", 0.5, u::kAngle},
      {"2.5 %", 0.025, u::kDimensionless},
      {"1.2 m", 1.2, u::kLength},
      {"150 kg", 150.0, u::kMass},
      {"1.15 MN/m", 1.15e6, u::kStiffness},
  };
  for (const auto& c : cases) {
    const auto q = ok(c.text);
    EXPECT_DOUBLE_EQ(q.value_in_si, c.si) << c.text;
    EXPECT_EQ(q.dimension, c.dim) << c.text;
  }
}

TEST(Units, KilometresPerHourIsExactlyOneOverThreePointSix) {
  // 1000/3600 applied as one rational factor: correctly rounded 250/9 and 1/3.6.
  EXPECT_EQ(ok("100 km/h").value_in_si, 100000.0 / 3600.0);
  EXPECT_EQ(ok("36 km/h").value_in_si, 10.0);
  EXPECT_EQ(ok("3.6 km/h").value_in_si, 1.0);
  EXPECT_EQ(ok("360 km/h").value_in_si, 100.0);
}

TEST(Units, MetreVersusMilliPrefix) {
  EXPECT_EQ(ok("1 m").dimension, u::kLength);
  EXPECT_DOUBLE_EQ(ok("1 m").value_in_si, 1.0);
  EXPECT_DOUBLE_EQ(ok("1 mm").value_in_si, 1e-3);
  EXPECT_EQ(ok("2 ms").dimension, u::kTime);
  EXPECT_DOUBLE_EQ(ok("2 ms").value_in_si, 2e-3);
  EXPECT_EQ(ok("3 min").dimension, u::kTime);
  EXPECT_DOUBLE_EQ(ok("3 min").value_in_si, 180.0);
  EXPECT_DOUBLE_EQ(ok("2 h").value_in_si, 7200.0);
  EXPECT_EQ(ok("1 Mg").dimension, u::kMass);
  EXPECT_DOUBLE_EQ(ok("1 Mg").value_in_si, 1000.0);  // megagram = tonne
  EXPECT_DOUBLE_EQ(ok("1 mg").value_in_si, 1e-6);
  EXPECT_DOUBLE_EQ(ok("1 m s").value_in_si, 1.0);  // metre second, not millisecond
  EXPECT_EQ(ok("1 m s").dimension, (u::Dimension{0, 2, 2}));
  EXPECT_EQ(ok("5 m/s").dimension, u::kSpeed);
}

TEST(Units, SiPrefixes) {
  const std::vector<std::pair<const char*, double>> prefixes{
      {"n", 1e-9}, {"u", 1e-6}, {"\u00B5", 1e-6}, {"\u03BC", 1e-6}, {"m", 1e-3},
      {"c", 1e-2}, {"k", 1e3},  {"M", 1e6},       {"G", 1e9}};
  for (const auto& [p, f] : prefixes) {
    for (const char* base : {"m", "s", "N", "Pa", "Hz", "J", "W", "rad"}) {
      const std::string text = std::string("3 ") + p + base;
      const auto q = ok(text);
      EXPECT_NEAR(q.value_in_si, 3 * f, 1e-15 * 3 * f) << text;
    }
    const std::string grams = std::string("3 ") + p + "g";
    EXPECT_NEAR(ok(grams).value_in_si, 3e-3 * f, 1e-15 * 3e-3 * f) << grams;
  }
  // Prefixes only on SI symbols.
  for (const char* bad : {"1 kh", "1 kt", "1 mmin", "1 k%", "1 kdeg"}) fails(bad);
}

TEST(Units, NumbersSignsAndExponents) {
  EXPECT_DOUBLE_EQ(ok("-3.5e-2 mm").value_in_si, -3.5e-5);
  EXPECT_DOUBLE_EQ(ok("+2 m").value_in_si, 2.0);
  EXPECT_DOUBLE_EQ(ok("\u22124 m").value_in_si, -4.0);  // Unicode minus sign
  EXPECT_DOUBLE_EQ(ok("1E3 N").value_in_si, 1000.0);
  EXPECT_DOUBLE_EQ(ok("2.5E+3 N").value_in_si, 2500.0);
  EXPECT_DOUBLE_EQ(ok(".5 m").value_in_si, 0.5);
  EXPECT_DOUBLE_EQ(ok("6mm").value_in_si, 0.006);
  EXPECT_DOUBLE_EQ(ok("1e3mm").value_in_si, 1.0);
  EXPECT_DOUBLE_EQ(ok("  7 kN \t").value_in_si, 7000.0);
  EXPECT_DOUBLE_EQ(ok("7\u00A0kN").value_in_si, 7000.0);  // no-break space
  const auto bare = ok("1.3e9");
  EXPECT_DOUBLE_EQ(bare.value_in_si, 1.3e9);
  EXPECT_EQ(bare.dimension, u::kDimensionless);
  EXPECT_DOUBLE_EQ(ok("-0.25").value_in_si, -0.25);
}

TEST(Units, Powers) {
  EXPECT_EQ(ok("1 m^-1").dimension, u::kWavenumber);
  EXPECT_EQ(ok("1 m^(-1)").dimension, u::kWavenumber);
  EXPECT_EQ(ok("1 s\u207B\u00B9").dimension, u::kFrequency);  // s⁻¹
  EXPECT_EQ(ok("0.1 1/m").dimension, u::kWavenumber);
  EXPECT_EQ(ok("2 rad/m").dimension, u::kWavenumber);
  EXPECT_EQ(ok("1 kg m^2").dimension, u::kMomentOfInertia);
  EXPECT_EQ(ok("1 N m/rad").dimension, u::kRotationalStiffness);
  EXPECT_EQ(ok("9.81 m/s^2").dimension, u::kAcceleration);
  EXPECT_EQ(ok("1 N/m^2").dimension, u::kPressure);
  EXPECT_EQ(ok("1 N s/m^2").dimension, u::kDampingPerLength);
  EXPECT_EQ(ok("1 kg^0.5").dimension, (u::Dimension{1, 0, 0}));
  // Half powers of prefixed units: (1 mm)^1.5 = 1e-4.5 m^1.5.
  EXPECT_NEAR(ok("1 N/mm^1.5").value_in_si, std::pow(1e3, 1.5), 1e-9);
  EXPECT_DOUBLE_EQ(ok("1 g/cm^3").value_in_si, 1000.0);
  EXPECT_DOUBLE_EQ(ok("1 km^2").value_in_si, 1e6);
  EXPECT_DOUBLE_EQ(ok("1 MN/m^1.5").value_in_si, 1e6);
}

TEST(Units, ErrorsUnknownUnitsWithSuggestions) {
  std::string e = fails("45 kn");
  EXPECT_TRUE(contains(e, "unknown unit \"kn\"")) << e;
  EXPECT_TRUE(contains(e, "did you mean \"kN\"")) << e;

  e = fails("10 hz");
  EXPECT_TRUE(contains(e, "\"Hz\"")) << e;
  e = fails("8 KG");
  EXPECT_TRUE(contains(e, "\"kg\"")) << e;
  e = fails("1 mn");  // both milli- and mega-newton
  EXPECT_TRUE(contains(e, "\"mN\"") && contains(e, "\"MN\"")) << e;
  e = fails("210 gpa");
  EXPECT_TRUE(contains(e, "\"GPa\"")) << e;

  // Units run together.
  e = fails("2500 Ns/m");
  EXPECT_TRUE(contains(e, "unknown unit \"Ns\"")) << e;
  EXPECT_TRUE(contains(e, "\"N s/m\"")) << e;
  e = fails("5 kNm");
  EXPECT_TRUE(contains(e, "\"kN m\"")) << e;
  e = fails("5 Nms/rad");
  EXPECT_TRUE(contains(e, "\"N m s/rad\"")) << e;

  // dB is not a unit.
  e = fails("-3 dB");
  EXPECT_TRUE(contains(e, "\"dB\" is a level, not a unit")) << e;
  e = fails("80 dB(A)");
  EXPECT_TRUE(contains(e, "\"dB\" is a level")) << e;

  // Common non-symbols.
  EXPECT_TRUE(contains(fails("100 kph"), "\"km/h\""));
  EXPECT_TRUE(contains(fails("3 sec"), "\"s\""));
  EXPECT_TRUE(contains(fails("30 degrees"), "\"deg\""));
  EXPECT_TRUE(contains(fails("10 tonnes"), "\"t\""));
  EXPECT_TRUE(contains(fails("5 psi"), "not supported"));
  e = fails("5 furlong");
  EXPECT_TRUE(contains(e, "unknown unit \"furlong\"")) << e;
  EXPECT_TRUE(contains(e, "SI symbols")) << e;
}

TEST(Units, ErrorsSyntax) {
  EXPECT_TRUE(contains(fails(""), "empty value"));
  EXPECT_TRUE(contains(fails("   "), "empty value"));
  EXPECT_TRUE(contains(fails("km/h"), "no number"));
  EXPECT_TRUE(contains(fails("nan"), "not a finite number"));
  EXPECT_TRUE(contains(fails("-inf m"), "not a finite number"));
  EXPECT_TRUE(contains(fails("1e999 m"), "out of range"));
  EXPECT_TRUE(contains(fails("5 m/s/s"), "more than one '/'"));
  EXPECT_TRUE(contains(fails("5 kg/(m s)"), "parentheses"));
  EXPECT_TRUE(contains(fails("5 m^1.3"), "whole or half"));
  EXPECT_TRUE(contains(fails("5 m^"), "must be followed by a power"));
  EXPECT_TRUE(contains(fails("1 300 kg"), "unexpected number \"300\""));
  EXPECT_TRUE(contains(fails("2,5 mm"), "decimal separator"));
  EXPECT_TRUE(contains(fails("5 N/"), "nothing after '/'"));
  EXPECT_TRUE(contains(fails("5 N.s/m"), "unexpected character '.'"));
  EXPECT_TRUE(contains(fails("5 m\u00B1"), "unexpected character '\u00B1'"));
}

TEST(Units, ParseAsChecksTheDimension) {
  std::string err;
  EXPECT_DOUBLE_EQ(u::parse_as("1300 MN/m", u::kStiffness, &err).value(), 1.3e9);
  EXPECT_DOUBLE_EQ(u::parse_as("1.3e9", u::kStiffness, &err).value(), 1.3e9);  // bare = SI
  EXPECT_DOUBLE_EQ(u::parse_as("100 km/h", u::kSpeed, &err).value(), 250.0 / 9.0);
  EXPECT_DOUBLE_EQ(u::parse_as("45 kN s/m", u::kDamping, &err).value(), 45000.0);
  EXPECT_DOUBLE_EQ(u::parse_as("30 deg", u::kAngle, &err).value(), std::numbers::pi / 6);
  EXPECT_DOUBLE_EQ(u::parse_as("2.5 %", u::kDimensionless, &err).value(), 0.025);
  EXPECT_DOUBLE_EQ(u::parse_as("10 kHz", u::kFrequency, &err).value(), 1e4);

  EXPECT_EQ(fails_as("8000 kg", u::kStiffness),
            "expected a stiffness in N/m (e.g. \"1300 MN/m\"), got a unit of mass (kg)");
  EXPECT_EQ(fails_as("10 t", u::kStiffness),
            "expected a stiffness in N/m (e.g. \"1300 MN/m\"), got a unit of mass (kg)");
  EXPECT_EQ(fails_as("1300 MN/m", u::kDamping),
            "expected a damping coefficient in N s/m (e.g. \"45 kN s/m\"), got a unit of "
            "stiffness (N/m)");
  EXPECT_EQ(fails_as("100 km", u::kSpeed),
            "expected a speed in m/s (e.g. \"100 km/h\"), got a unit of length (m)");
  EXPECT_EQ(fails_as("5 %", u::kLength),
            "expected a length in m (e.g. \"6 mm\"), got a dimensionless unit");
  EXPECT_EQ(fails_as("1 m", u::kDimensionless),
            "expected a dimensionless number (e.g. \"0.25\"), got a unit of length (m)");
  EXPECT_EQ(fails_as("1 kg/s^3", u::kForce),
            "expected a force in N (e.g. \"100 kN\"), got a unit of dimension kg/s^3");

  // "N/m s" is N/(m s): say what was probably meant.
  std::string e = fails_as("45000 N/m s", u::kDamping);
  EXPECT_TRUE(contains(e, "did you mean \"N s/m\"")) << e;
  // rad/s has the dimension of Hz but a different magnitude.
  e = fails_as("628 rad/s", u::kFrequency);
  EXPECT_TRUE(contains(e, "angular frequency")) << e;
  // Parse errors pass through.
  e = fails_as("45 kn", u::kForce);
  EXPECT_TRUE(contains(e, "did you mean \"kN\"")) << e;
}

TEST(Units, NamesAndExamples) {
  EXPECT_EQ(u::dimension_name(u::kStiffness), "stiffness");
  EXPECT_EQ(u::dimension_name(u::kDamping), "damping coefficient");
  EXPECT_EQ(u::dimension_name(u::kSpeed), "speed");
  EXPECT_EQ(u::dimension_name(u::kLength), "length");
  EXPECT_EQ(u::dimension_name(u::kMass), "mass");
  EXPECT_EQ(u::dimension_name(u::kHertzConstant), "Hertz contact constant");
  EXPECT_EQ(u::si_unit_name(u::kStiffness), "N/m");
  EXPECT_EQ(u::si_unit_name(u::kDamping), "N s/m");
  EXPECT_EQ(u::si_unit_name(u::kDensity), "kg/m^3");
  EXPECT_EQ(u::si_unit_name(u::kHertzConstant), "N/m^1.5");
  EXPECT_EQ(u::si_unit_name(u::kFrequency), "Hz");
  EXPECT_EQ(u::si_unit_name(u::kSpeed), "m/s");
  EXPECT_EQ(u::si_unit_name(u::Dimension{2, 0, -6}), "kg/s^3");
  EXPECT_EQ(u::si_unit_name(u::Dimension{0, 1, 0}), "m^0.5");
  EXPECT_EQ(u::si_unit_name(u::Dimension{0, 0, -6}), "1/s^3");
  EXPECT_EQ(u::dimension_name(u::Dimension{2, 0, -6}), "quantity in kg/s^3");
  EXPECT_EQ(u::dimension_example(u::kStiffness), "1300 MN/m");
  EXPECT_EQ(u::dimension_example(u::Dimension{2, 0, -6}), "1 kg/s^3");
}

TEST(Units, EveryNamedUnitAndExampleParsesBack) {
  const std::vector<u::Dimension> dims{
      u::kLength,          u::kMass,         u::kTime,          u::kFrequency,
      u::kSpeed,           u::kAcceleration, u::kForce,         u::kStiffness,
      u::kDamping,         u::kPressure,     u::kDensity,       u::kArea,
      u::kSecondMomentOfArea, u::kMomentOfInertia, u::kRotationalStiffness,
      u::kHertzConstant,   u::kMassPerLength, u::kVolume,       u::kWavenumber,
      u::kDampingPerLength, u::kRotationalDamping, u::kPower,   u::Dimension{2, 0, -6},
      u::Dimension{2, -1, -4}};
  for (const auto& d : dims) {
    const std::string one = "1 " + u::si_unit_name(d);
    const auto q = ok(one);
    EXPECT_EQ(q.dimension, d) << one;
    EXPECT_DOUBLE_EQ(q.value_in_si, 1.0) << one;
    std::string err;
    EXPECT_TRUE(u::parse_as(u::dimension_example(d), d, &err).has_value())
        << u::dimension_example(d) << ": " << err;
  }
  std::string err;
  EXPECT_TRUE(u::parse_as(u::dimension_example(u::kDimensionless), u::kDimensionless, &err));
}
