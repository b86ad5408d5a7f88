// Aero model "full_potential" in case files (io/case_file/aero/full_potential.hpp, built by
// impl/build_full_potential.ipp): report 000's coupled method as the store-load model
// (aero/full_potential/full_potential_aero.hpp). The coarse wing, pylon and store of
// full_potential_case_test.cpp, few panels, a 0.5 m box: the whole file is cheap.
//  - the case loads, writes back to the same spec, builds and says what the carriage solve did;
//  - the wiring: the linear limit ("nonlinear": false) gives aero model "panel"'s coefficients
//    with the same paneling at carriage and at a moved pose (the same solve: to 1e-10);
//  - the band's Newton keys reach the model;
//  - hostile inputs are refused before any work, naming the key;
//  - a short run with the held aero step ends normally.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "aero_store/store_query.hpp"
#include "case_fixtures.hpp"
#include "runner_fixtures.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/build_full_potential.hpp"
#include "storesep/io/case_file/detail/json.hpp"
#include "storesep/io/case_file/parse.hpp"
#include "storesep/io/case_file/write.hpp"
#include "support/coarse_settings.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {

using namespace storesep;
using namespace storesep::io::case_file;
using nlohmann::json;
using Catch::Matchers::Contains;

json fp_aero_case() { return test::coarse_fp_aero_case(); }

case_spec parsed(const json& c) { return parse_case(c, ".", "test"); }
invalid_input error_of(const json& c) {
  return test::thrown_by([&] { (void)build_case(parsed(c)); });
}
}  // namespace

TEST_CASE("A case with aero model \"full_potential\" loads, writes back, builds and reports the carriage solve",
          "[case_file][case_fp_aero][coarse_under_sanitizers]") {
  const json c = fp_aero_case();
  const case_spec spec = parsed(c);
  const full_potential_aero_spec& a = std::get<full_potential_aero_spec>(spec.aero);
  REQUIRE(a.full_potential);
  CHECK(a.full_potential->spacing == 0.5);
  CHECK(a.drop_distance == 0.5);
  const json written = to_json(spec);
  CHECK(parse_case(written, ".", "again") == spec);
  CHECK(written["aero"]["model"] == "full_potential");

  const case_setup s = build_case(spec);
  INFO(s.aero_description);
  CHECK_THAT(s.aero_description, Contains("coupled full potential"));
  CHECK_THAT(s.aero_description, Contains("outer iterations"));
  CHECK_THAT(s.aero_description, Contains("warm-started from the carriage G"));
  const aero_coefficients<double> l = test::coefficients_at(s.aero, s.carriage, s.flight, s.store);
  CHECK(std::isfinite(l.CN));
  CHECK(l.CA == Approx(0.3));
}

TEST_CASE("Aero model \"full_potential\" in the linear limit gives aero model \"panel\"'s coefficients",
          "[case_file][case_fp_aero][coarse_under_sanitizers]") {
  // "nonlinear": false: G_nl ≡ 0, so the coupled loop's panel solve is the panel model's own
  // (full_potential_aero.hpp, "Measured"): the same numbers to round-off through the case file.
  json c = fp_aero_case();
  c["aero"]["full_potential"]["nonlinear"] = false;
  json p = c;
  p["aero"].erase("full_potential");
  p["aero"].erase("drop_distance");
  p["aero"].erase("lateral_half_width");
  p["aero"].erase("aft_drift");
  p["aero"]["model"] = "panel";
  const case_setup f = build_case(parsed(c)), q = build_case(parsed(p));
  for (double drop : {0.0, 0.3}) {
    rigid_body_state<double> x = f.carriage;
    x.p_WB_W.z() += drop;
    x.q_WB = x.q_WB * Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * drop, Eigen::Vector3d::UnitY()));
    const aero_coefficients<double> a = test::coefficients_at(f.aero, x, f.flight, f.store),
                                    b = test::coefficients_at(q.aero, x, q.flight, q.store);
    INFO("drop " << drop << ": CN " << a.CN << " / " << b.CN << ", Cm " << a.Cm << " / " << b.Cm);
    CHECK(a.CN == Approx(b.CN).epsilon(1e-10).margin(1e-12));
    CHECK(a.CY == Approx(b.CY).epsilon(1e-10).margin(1e-12));
    CHECK(a.Cl == Approx(b.Cl).epsilon(1e-10).margin(1e-12));
    CHECK(a.Cm == Approx(b.Cm).epsilon(1e-10).margin(1e-12));
    CHECK(a.Cn == Approx(b.Cn).epsilon(1e-10).margin(1e-12));
    CHECK(std::abs(b.CN) > 1e-3);
  }
}

TEST_CASE("Aero model \"full_potential\" passes the band's Newton keys to the model",
          "[case_file][case_fp_aero][coarse_under_sanitizers]") {
  // The keys of the flowfield's full_potential block (band_newton, band_picard_steps) reach the
  // store-load model's band settings as they reach the flowfield's (they were once read and
  // dropped here: a key that is accepted and ignored is a quiet error).
  json c = fp_aero_case();
  c["aero"]["full_potential"]["band_newton"] = true;
  c["aero"]["full_potential"]["band_picard_steps"] = 2;
  const case_spec spec = parsed(c);
  const auto m = make_full_potential_aero(spec, build_flight(spec.flight));
  CHECK(m->options().field.band.newton.enabled);
  CHECK(m->options().field.band.newton.picard_iterations == 2);
  const auto plain = make_full_potential_aero(parsed(fp_aero_case()), build_flight(spec.flight));
  CHECK_FALSE(plain->options().field.band.newton.enabled);
}

TEST_CASE("Hostile \"full_potential\" aero settings are refused before any work, naming the key",
          "[case_file][case_fp_aero][coarse_under_sanitizers]") {
  const std::string fp = "aero.full_potential.";
  {
    json c = fp_aero_case();
    c["aero"]["full_potential"]["spacing"] = -0.5;
    CHECK(error_of(c).field() == fp + "spacing");
  }
  {
    json c = fp_aero_case();
    c["aero"]["full_potential"]["spacing"] = 0.02;  // the cell budget, before any solve
    const invalid_input e = error_of(c);
    CHECK(e.field() == fp + "spacing");
    CHECK_THAT(e.what(), Contains("this box needs"));
  }
  {
    json c = fp_aero_case();
    c["aero"]["full_potential"]["relaxation"] = 1.5;
    CHECK(error_of(c).field() == fp + "relaxation");
  }
  {
    json c = fp_aero_case();
    c["aero"]["drop_distance"] = -1.0;
    CHECK(error_of(c).field() == "aero.drop_distance");
  }
  {
    json c = fp_aero_case();
    c["aero"]["pressure_kutta"] = true;
    CHECK(error_of(c).field() == "aero.pressure_kutta");
  }
  {
    json c = fp_aero_case();
    c.erase("aircraft");
    CHECK(test::thrown_by([&] { (void)parsed(c); }).field() == "aircraft");
  }
  {
    json c = fp_aero_case();
    c["aero"]["full_potential"]["max_outer_iterations"] = 2;  // the carriage loop cannot converge in 2
    CHECK(error_of(c).field() == fp + "max_outer_iterations");
  }
}

TEST_CASE("A short release with aero model \"full_potential\" and the held aero step runs to its end",
          "[case_file][case_fp_aero][coarse_under_sanitizers]") {
  json c = fp_aero_case();
  c["aero"]["step"] = 0.005;
  c["step_controller"]["dt"] = 2.5e-3;
  c["termination"]["end_time"] = 0.015;
  test::temp_dir dir;
  const test::run_outcome r = test::run_in_process(dir.write("fp_aero.json", c.dump(2)), dir.path() / "out");
  INFO(r.out << r.err);
  CHECK(r.code == io::output::ok);
}

}  // namespace STORESEP_UNITY_ID
