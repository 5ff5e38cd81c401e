// ergolift-human: byte-identical regeneration of the committed model, sex and mass scaling,
// and the error behaviour on bad input (one line on stderr, non-zero exit, no file).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "urdf_checks.hpp"

namespace {

namespace fs = std::filesystem;
using ergolift::test::expect_inertias;
using ergolift::test::total_mass;
using ergolift::test::z_range;

const std::string committed_human =
    std::string(ERGOLIFT_SOURCE_DIR) + "/models/humans/human_m_180cm_75kg.urdf";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

class HumanGenerator : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ergolift_human_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  struct Run {
    int status;
    std::string err;
  };

  Run run(const std::vector<std::string>& args) {
    std::string cmd = quote(ERGOLIFT_HUMAN_EXE);
    for (const auto& a : args) {
      cmd += ' ';
      cmd += quote(a);
    }
    const fs::path err = dir_ / "stderr.txt";
    cmd += " 2> ";
    cmd += quote(err.string());
    cmd += " > /dev/null";
    const int raw = std::system(cmd.c_str());
    Run r{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read(err)};
    fs::remove(err);
    return r;
  }

  fs::path generate(const std::string& name, const std::string& h, const std::string& m,
                    const std::string& sex) {
    const fs::path out = dir_ / name;
    const Run r = run({"--height", h, "--mass", m, "--sex", sex, "-o", out.string()});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    return out;
  }

  std::vector<fs::path> files() const {
    std::vector<fs::path> f;
    for (const auto& e : fs::directory_iterator(dir_)) f.push_back(e.path());
    return f;
  }

  fs::path dir_;
};

TEST_F(HumanGenerator, RegeneratesTheCommittedModelByteForByte) {
  const fs::path out = generate("human.urdf", "1.80", "75.4", "male");
  const std::string expected = read(committed_human);
  ASSERT_FALSE(expected.empty()) << committed_human;
  EXPECT_TRUE(read(out) == expected) << "regenerate with: ergolift-human --height 1.80 "
                                        "--mass 75.4 --sex male -o "
                                     << committed_human;
}

TEST_F(HumanGenerator, FemaleAndMaleDiffer) {
  const fs::path f = generate("f.urdf", "1.65", "60", "female");
  const fs::path m = generate("m.urdf", "1.65", "60", "male");
  EXPECT_NE(read(f), read(m));
  for (const auto& [p, thigh_fraction] : {std::pair{f, 0.1478}, std::pair{m, 0.1416}}) {
    const auto model = urdf::parseURDFFile(p.string());
    ASSERT_TRUE(model);
    EXPECT_NEAR(total_mass(*model), 60.0, 1e-9);
    const auto [lo, hi] = z_range(*model);
    EXPECT_NEAR(hi - lo, 1.65, 1e-8);
    EXPECT_NEAR(model->getLink("l_thigh")->inertial->mass, thigh_fraction * 60.0, 1e-6);
  }
}

TEST_F(HumanGenerator, MassesScaleWithBodyMassAndHeightIsKept) {
  const auto light = urdf::parseURDFFile(generate("a.urdf", "1.72", "60", "male").string());
  const auto heavy = urdf::parseURDFFile(generate("b.urdf", "1.72", "90", "male").string());
  ASSERT_TRUE(light && heavy);
  EXPECT_NEAR(total_mass(*light), 60.0, 1e-9);
  EXPECT_NEAR(total_mass(*heavy), 90.0, 1e-9);
  int segments = 0;
  for (const auto& [name, link] : light->links_) {
    if (!link->inertial) continue;
    ++segments;
    EXPECT_NEAR(heavy->getLink(name)->inertial->mass / link->inertial->mass, 1.5, 1e-5) << name;
  }
  EXPECT_EQ(segments, 16);
  for (const auto* m : {light.get(), heavy.get()}) {
    const auto [lo, hi] = z_range(*m);
    EXPECT_NEAR(hi - lo, 1.72, 1e-8);
  }
}

TEST_F(HumanGenerator, CornersOfTheAcceptedRangeGiveValidModels) {
  for (const auto& [h, m, sex] : {std::tuple{"1.2", "200", "female"}, {"1.2", "30", "male"},
                                  {"2.2", "30", "female"}, {"2.2", "200", "male"}}) {
    const auto model = urdf::parseURDFFile(generate("c.urdf", h, m, sex).string());
    ASSERT_TRUE(model) << h << " " << m << " " << sex;
    EXPECT_NEAR(total_mass(*model), std::stod(m), 1e-9);
    const auto [lo, hi] = z_range(*model);
    EXPECT_NEAR(hi - lo, std::stod(h), 1e-8);
    expect_inertias(*model);
  }
}

TEST_F(HumanGenerator, BadInputPrintsOneLineExitsNonZeroAndWritesNothing) {
  const std::string out = (dir_ / "x.urdf").string();
  fs::create_directories(dir_ / "sub");
  { std::ofstream(dir_ / "plain_file") << "x"; }
  const std::string under_file = (dir_ / "plain_file" / "x.urdf").string();
  struct Case {
    std::vector<std::string> args;
    std::vector<std::string> mentions;  // the option and the value the line must name
  };
  const std::vector<Case> cases{
      {{"--height", "abc", "--mass", "70", "-o", out}, {"--height", "abc"}},
      {{"--height", "", "--mass", "70", "-o", out}, {"--height", "''"}},
      {{"--height", "1.80m", "--mass", "70", "-o", out}, {"--height", "1.80m"}},
      {{"--height", "1.1", "--mass", "70", "-o", out}, {"--height", "1.1"}},
      {{"--height", "2.5", "--mass", "70", "-o", out}, {"--height", "2.5"}},
      {{"--height", "nan", "--mass", "70", "-o", out}, {"--height", "nan"}},
      {{"--height", "1.8", "--mass", "25", "-o", out}, {"--mass", "25"}},
      {{"--height", "1.8", "--mass", "250", "-o", out}, {"--mass", "250"}},
      {{"--height", "1.8", "--mass", "-70", "-o", out}, {"--mass", "-70"}},
      {{"--height", "1.8", "--mass", "inf", "-o", out}, {"--mass", "inf"}},
      {{"--height", "1.8", "--mass", "70", "--sex", "other", "-o", out}, {"--sex", "other"}},
      {{"--height", "1.8", "--mass", "70", "--weight", "70", "-o", out}, {"--weight"}},
      {{"--mass", "70", "-o", out}, {"--height"}},
      {{"--height", "1.8", "-o", out}, {"--mass"}},
      {{"--height", "1.8", "--mass", "70"}, {"-o"}},
      {{"--height", "1.8", "--mass", "70", "-o"}, {"-o"}},
      {{"--height", "1.8", "--height", "1.7", "--mass", "70", "-o", out}, {"--height", "1.7"}},
      {{"--height", "1.8", "--mass", "70", "-o", under_file}, {"-o", under_file}},
      {{"--height", "1.8", "--mass", "70", "-o", (dir_ / "missing" / "x.urdf").string()},
       {"-o", "missing"}},
  };
  for (const auto& c : cases) {
    std::string line;
    for (const auto& a : c.args) line += a + " ";
    const Run r = run(c.args);
    EXPECT_NE(r.status, 0) << line;
    ASSERT_FALSE(r.err.empty()) << line;
    EXPECT_EQ(r.err.back(), '\n') << line;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << line << ": " << r.err;
    for (const auto& w : c.mentions) EXPECT_NE(r.err.find(w), std::string::npos) << r.err;
    // Nothing written: only the folders made above are there.
    for (const auto& f : files()) {
      EXPECT_TRUE(f.filename() == "sub" || f.filename() == "plain_file") << line << f;
    }
  }
}

}  // namespace
