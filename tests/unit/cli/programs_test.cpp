// The programs as a user meets them: --help answers on stdout with exit 0; a bad argument
// is one line on stderr naming the option and the value, an exit status other than zero,
// and no file written.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status = -1;
  std::string out, err;
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Programs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ergolift_programs_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Outcome run(const std::string& program, const std::string& args) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = "cd '" + dir_.string() + "' && " + program + " " + args + " > '" + out.string() +
                                "' 2> '" + err.string() + "' < /dev/null";
    const int s = std::system(command.c_str());
    Outcome r;
    r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
    r.out = read_text(out);
    r.err = read_text(err);
    fs::remove(out);
    fs::remove(err);
    return r;
  }

  // Files in the test's folder other than the captured output.
  std::vector<std::string> written() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    return names;
  }

  fs::path dir_;
};

TEST_F(Programs, EveryProgramAndCommandAnswersHelpOnStdout) {
  const std::vector<std::pair<std::string, std::string>> programs = {
      {ERGOLIFT_BIN, "--help"},          {ERGOLIFT_BIN, "sim --help"},      {ERGOLIFT_BIN, "plan --help"},
      {ERGOLIFT_BIN, "stream --help"},   {ERGOLIFT_PLAN_BIN, "--help"},     {ERGOLIFT_SIM_BIN, "--help"},
      {ERGOLIFT_HUMAN_BIN, "--help"},    {ERGOLIFT_QP_BIN, "--help"},       {ERGOLIFT_STREAM_BIN, "--help"},
      {ERGOLIFT_RT_BIN, "--help"},       {ERGOLIFT_RT_BIN, "run --help"},   {ERGOLIFT_RT_BIN, "bench --help"},
      {ERGOLIFT_RT_BIN, "check --help"},
      {ERGOLIFT_CAN_PLAN_BIN, "--help"}, {ERGOLIFT_CODEGEN_BIN, "--help"}};
  for (const auto& [program, args] : programs) {
    const Outcome r = run(program, args);
    const std::string name = fs::path(program).filename().string() + " " + args;
    EXPECT_EQ(r.status, 0) << name << ": " << r.err;
    EXPECT_NE(r.out.find("usage"), std::string::npos) << name << ": " << r.out;
    EXPECT_TRUE(r.err.empty()) << name << ": " << r.err;
  }
  EXPECT_TRUE(written().empty());
}

struct BadCase {
  std::string program, args, mention;
};

TEST_F(Programs, OutOfRangeArgumentsAreOneLineAndWriteNothing) {
  std::ofstream(dir_ / "huge.qp") << "ergolift-qp-problem 1\nsizes 1000000 1 1\nH\n1\n";
  const std::vector<BadCase> cases = {
      {ERGOLIFT_PLAN_BIN, "--heights 0.75:0.35:10 --out refs.yaml", "FROM must be below TO"},
      {ERGOLIFT_PLAN_BIN, "--heights 0.35:0.35:5 --out refs.yaml", "FROM must be below TO"},
      {ERGOLIFT_QP_BIN, "huge.qp", "fit in the file"},
      {ERGOLIFT_RT_BIN, "bench --ticks 2000000000", "from 1 to 10000000, got '2000000000'"},
      {ERGOLIFT_RT_BIN, "check --seconds 1e9", "--seconds: expected 0.1 to 600, got '1e9'"},
      {ERGOLIFT_RT_BIN, "check --priority 100", "--priority: expected an integer from 1 to 99, got '100'"},
      {ERGOLIFT_SIM_BIN, "--duration 1e9 --out run --no-plots", "--duration: 1e9 s is beyond 14400"},
      {ERGOLIFT_STREAM_BIN, "--input synthetic --count 0.5", "--count: '0.5' is not a whole number"},
      {ERGOLIFT_STREAM_BIN, "--input synthetic --seed 1e20", "--seed: '1e20' is not a whole number"},
      {ERGOLIFT_STREAM_BIN, "--input synthetic --duration 1e7", "beyond 360000"},
  };
  for (const BadCase& c : cases) {
    const Outcome r = run(c.program, c.args);
    const std::string name = fs::path(c.program).filename().string() + " " + c.args;
    EXPECT_NE(r.status, 0) << name;
    EXPECT_NE(r.err.find(c.mention), std::string::npos) << name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << name << ": " << r.err;
    std::vector<std::string> files = written();
    files.erase(std::remove(files.begin(), files.end(), "huge.qp"), files.end());
    EXPECT_TRUE(files.empty()) << name << " wrote " << files.front();
  }
}

// The preflight on this machine: every item has its line, and the CAN interfaces of the
// compiled-in drives, which this kernel cannot have, fail it by name.
TEST_F(Programs, TheRobotComputersPreflightNamesEveryItemAndFailsOnMissingInterfaces) {
  const Outcome r = run(ERGOLIFT_RT_BIN, "check --seconds 0.2 --ticks 200");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  for (const char* item : {"  kernel: ", "  memlock: ", "  sched_fifo: ", "  wake-up: ", "  clock: ", "  tick: "})
    EXPECT_NE(r.out.find(item), std::string::npos) << item << " missing:\n" << r.out;
  EXPECT_NE(r.out.find("FAIL  can can0: no such interface"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cannot run the loop"), std::string::npos) << r.out;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("this computer", 0) == 0) continue;
    EXPECT_TRUE(line.rfind("PASS  ", 0) == 0 || line.rfind("WARN  ", 0) == 0 || line.rfind("FAIL  ", 0) == 0) << line;
  }
  EXPECT_TRUE(written().empty());
}

}  // namespace
