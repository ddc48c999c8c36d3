// Parameter sweeps: the design (axes, full factorial, CSV tables and their errors) and a parallel
// sweep of the free-fall example checked against the closed-form apex of each case.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "run/sweep.hpp"
#include "support/approx.hpp"
#include "support/scenario.hpp"

using namespace necksim;

namespace {

std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p;
}

// The error message of `f` (empty if it did not throw InputError).
template <class F>
std::string inputError(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST(SweepDesign, AxisSplitsAtCommasOutsideQuotesAndBrackets) {
  const auto a = sweep::parseAxis(R"(node.stone.velocity=[0.0, 0.0, 4.0],[1,2,3] , "a,b",7)", 0);
  EXPECT_EQ(a.key, "node.stone.velocity");
  ASSERT_EQ(a.values.size(), 4u);
  EXPECT_EQ(a.values[0], "[0.0, 0.0, 4.0]");
  EXPECT_EQ(a.values[1], "[1,2,3]");
  EXPECT_EQ(a.values[2], "\"a,b\"");
  EXPECT_EQ(a.values[3], "7");
}

TEST(SweepDesign, BadAxesPointAtTheArgument) {
  EXPECT_NE(inputError([] { sweep::parseAxis("simulation.end_time", 2); }).find("--vary #3"),
            std::string::npos);
  const std::string empty = inputError([] { sweep::parseAxis("k=1,,3", 0); });
  EXPECT_NE(empty.find("--vary #1 'k=1,,3':1:5: error"), std::string::npos)
      << empty;  // column of the empty value
  EXPECT_NE(empty.find("value 2 is empty"), std::string::npos) << empty;
  EXPECT_NE(inputError([] { sweep::parseAxis("=1,2", 0); }).find("has no key"), std::string::npos);
  const std::string twice = inputError([] {
    sweep::fullFactorial({sweep::parseAxis("a=1,2", 0), sweep::parseAxis("a=3", 1)});
  });
  EXPECT_NE(twice.find("already varies"), std::string::npos) << twice;
  const std::string huge = inputError([] {
    std::vector<sweep::Axis> axes;
    for (int k = 0; k < 7; ++k)
      axes.push_back(sweep::parseAxis(fmt::format("k{}=1,2,3,4,5,6,7,8,9,10", k), k));
    sweep::fullFactorial(axes);
  });
  EXPECT_NE(huge.find("--vary #7"), std::string::npos) << huge;  // the axis that crosses 10^6 cases
  EXPECT_NE(huge.find("larger than 1000000 cases"), std::string::npos) << huge;
}

TEST(SweepDesign, FullFactorialVariesTheLastAxisFastest) {
  const auto cases =
      sweep::fullFactorial({sweep::parseAxis("a=1,2", 0), sweep::parseAxis("b=x,y,z", 1)});
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(cases[0].label, "case_0001");
  EXPECT_EQ(cases[5].label, "case_0006");
  EXPECT_EQ(cases[0].overrides(), (std::vector<std::string>{"a=1", "b=x"}));
  EXPECT_EQ(cases[1].overrides(), (std::vector<std::string>{"a=1", "b=y"}));
  EXPECT_EQ(cases[3].overrides(), (std::vector<std::string>{"a=2", "b=x"}));
  EXPECT_EQ(cases[5].overrides(), (std::vector<std::string>{"a=2", "b=z"}));
}

TEST(SweepDesign, CsvTableWithAndWithoutLabels) {
  const auto labelled =
      sweep::readDesign(writeTemp("necksim_design_a.csv",
                                  "# a comment\ncase,head_neck.activation,simulation.end_time\n"
                                  "passive,cadaver,0.2\n\nbraced,\"human_with_notice\",0.25\n"));
  ASSERT_EQ(labelled.size(), 2u);
  EXPECT_EQ(labelled[0].label, "passive");
  EXPECT_EQ(labelled[1].overrides(),
            (std::vector<std::string>{"head_neck.activation=\"human_with_notice\"",
                                      "simulation.end_time=0.25"}));
  const auto plain = sweep::readDesign(writeTemp("necksim_design_b.csv", "k\n1\n2\n"));
  ASSERT_EQ(plain.size(), 2u);
  EXPECT_EQ(plain[1].label, "row_0002");
  EXPECT_EQ(plain[1].overrides(), (std::vector<std::string>{"k=2"}));
}

TEST(SweepDesign, CsvErrorsGiveFileLineAndColumn) {
  auto err = [](const std::string& text) {
    const auto p = writeTemp("necksim_design_bad.csv", text);
    return inputError([&] { sweep::readDesign(p); });
  };
  EXPECT_NE(err("a,b\n1,2\n3\n")
                .find("necksim_design_bad.csv:3:1: error: design: row has 1 cells, expected 2"),
            std::string::npos);
  EXPECT_NE(err("a,b\n1, \n").find("necksim_design_bad.csv:2:3: error: design 'b': cell is empty"),
            std::string::npos)
      << err("a,b\n1, \n");
  EXPECT_NE(
      err("case,a\n../up,1\n").find(":2:1: error: design 'case': label is not a plain file name"),
      std::string::npos);
  EXPECT_NE(
      err("case,a\nx,1\nx,2\n").find(":3:1: error: design 'x': label is used by an earlier row"),
      std::string::npos);
  EXPECT_NE(err("a,a\n1,2\n").find(":1:3: error: design 'a': is named twice"), std::string::npos);
  EXPECT_NE(err("a\n").find("no cases"), std::string::npos);
  EXPECT_NE(inputError([] {
              sweep::readDesign("/nonexistent/design.csv");
            }).find("cannot read the design table"),
            std::string::npos);
}

TEST(Sweep, ParallelFreeFallCasesReachTheirClosedFormApex) {
  // The stone of examples/free-fall.toml thrown up at 4 and 8 m/s, with two masses: its apex is
  // 10 m + v^2 / (2 g) at t = v / g whatever the mass; 4 cases on 2 threads.
  sweep::Options o;
  o.scenario = test::sourceDir() + "/examples/free-fall.toml";
  o.cases = sweep::fullFactorial(
      {sweep::parseAxis("node.stone.velocity=[0.0, 0.0, 4.0],[0.0, 0.0, 8.0]", 0),
       sweep::parseAxis("node.stone.mass=0.5,2.0", 1)});
  o.out = std::filesystem::temp_directory_path() / "necksim_sweep_free_fall";
  std::filesystem::remove_all(o.out);
  o.jobs = 2;
  o.channels = {"stone_z"};
  o.case_outputs = sweep::CaseOutputs::Summary;
  size_t calls = 0;
  o.progress = [&](size_t done, size_t total, const std::string&) {
    ++calls;
    EXPECT_EQ(total, 4u);
    EXPECT_EQ(done, calls);  // serialised, in order of completion
  };
  const auto j = sweep::runSweep(o);
  EXPECT_EQ(calls, 4u);
  EXPECT_EQ(j["completed"], 4);
  ASSERT_EQ(j["cases"].size(), 4u);
  const double g = 9.81;
  for (size_t i = 0; i < 4; ++i) {
    const auto& row = j["cases"][i];
    const double v = i < 2 ? 4.0 : 8.0;
    EXPECT_EQ(row["status"], "completed");
    EXPECT_NEAR_REL(row["peaks"]["stone_z"][0].get<double>(), 10.0 + v * v / (2 * g), 1e-6, 0.0);
    EXPECT_NEAR(row["peaks"]["stone_z"][1].get<double>(), v / g, 1e-3);  // output every 1 ms
    EXPECT_LT(row["energy_error"].get<double>(), 1e-6);
    EXPECT_TRUE(std::filesystem::exists(o.out / "cases" / row["label"].get<std::string>() /
                                        "summary.json"));
  }
  // the table: names, units, one row per case; the varied keys first
  std::ifstream csv(o.out / "sweep.csv");
  std::string header, units, line;
  std::getline(csv, header);
  std::getline(csv, units);
  EXPECT_EQ(header.rfind("case,node.stone.velocity,node.stone.mass,status,", 0), 0u) << header;
  EXPECT_NE(header.find(",stone_z_peak,stone_z_peak_time"), std::string::npos) << header;
  EXPECT_NE(units.find(",m,s"), std::string::npos) << units;
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 4);
  EXPECT_TRUE(std::filesystem::exists(o.out / "sweep.json"));
}

TEST(Sweep, ABadFirstCaseStopsWithItsLocationAndALaterBadCaseIsARow) {
  sweep::Options o;
  o.scenario = test::sourceDir() + "/examples/free-fall.toml";
  o.out = std::filesystem::temp_directory_path() / "necksim_sweep_bad";
  std::filesystem::remove_all(o.out);
  o.jobs = 1;
  o.case_outputs = sweep::CaseOutputs::None;
  o.cases = sweep::fullFactorial({sweep::parseAxis("node.stone.mass=-1.0,1.0", 0)});
  const std::string first = inputError([&] { sweep::runSweep(o); });
  EXPECT_EQ(first.rfind("--vary #1 'node.stone.mass=-1.0,1.0':1:1: error", 0), 0u)
      << first;  // points at the axis
  EXPECT_NE(first.find("sweep case 'case_0001', node.stone.mass=-1.0"), std::string::npos) << first;
  // a bad value in a design table points at its cell
  o.cases = sweep::readDesign(
      writeTemp("necksim_design_mass.csv", "case,node.stone.mass\nheavy,  -2.0\n"));
  const std::string cell = inputError([&] { sweep::runSweep(o); });
  EXPECT_NE(cell.find("necksim_design_mass.csv:2:7: error"), std::string::npos) << cell;
  o.cases = sweep::fullFactorial({sweep::parseAxis("node.stone.mass=1.0,-1.0", 0)});
  const auto j = sweep::runSweep(o);
  EXPECT_EQ(j["completed"], 1);
  EXPECT_EQ(j["cases"][1]["status"], "error");
  EXPECT_NE(j["cases"][1]["message"].get<std::string>().find("mass"), std::string::npos);
  EXPECT_FALSE(
      std::filesystem::exists(o.out / "cases"));  // CaseOutputs::None leaves only the table
  o.channels = {"no_such_channel"};
  EXPECT_NE(inputError([&] { sweep::runSweep(o); }).find("'no_such_channel': is not a channel"),
            std::string::npos);
}
