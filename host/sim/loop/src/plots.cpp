// PNG plots of a simulation log (simulation.hpp: write_plots), drawn by gnuplot from the
// columns of log.csv by name.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ergolift/sim/simulation.hpp"

extern char** environ;

namespace ergolift::sim {
namespace {

namespace fs = std::filesystem;

// gnuplot's single-quoted string: only ' needs doubling.
std::string quoted(const std::string& s) {
  std::string o = "'";
  for (char c : s) {
    if (c == '\'') o += '\'';
    o += c;
  }
  return o + "'";
}

std::string column(const std::string& name) { return "(column(\"" + name + "\"))"; }

// One plot command with a line per (column, title).
std::string lines(const std::string& csv, const std::vector<std::pair<std::string, std::string>>& series) {
  std::string o = "plot ";
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (i) o += ", \\\n     ";
    o += quoted(csv) + " using " + column("time") + ":" + column(series[i].first) +
         " with lines title " + quoted(series[i].second);
  }
  return o + "\n";
}

std::string script(const fs::path& csv, const fs::path& out, const SimReport& r) {
  const std::string c = csv.string();
  auto png = [&](const std::string& name, int width, int height) {
    return "set output " + quoted((out / name).string()) + "\nset terminal pngcairo size " +
           std::to_string(width) + "," + std::to_string(height) + "\n";
  };
  std::ostringstream o;
  o << "# ergolift sim: plots of " << c << " (motion " << r.motion << ")\n"
    << "set datafile separator ','\nset datafile columnheaders\nset grid\nset key outside right\n"
    << "set xlabel 'time (s)'\n";
  // The box against its desired position.
  o << png("box_position.png", 900, 900) << "set multiplot layout 3,1 title 'box position'\n";
  for (const char* a : {"x", "y", "z"}) {
    o << "set ylabel '" << a << " (m)'\n"
      << lines(c, {{std::string("p_object_") + a, "box"}, {std::string("p_object_des_") + a, "desired"}});
  }
  o << "unset multiplot\n";
  // Tracking errors.
  o << png("box_tracking_error.png", 900, 600) << "set multiplot layout 2,1 title 'box tracking error'\n"
    << "set ylabel 'position (m)'\n"
    << lines(c, {{"error_x", "x"}, {"error_y", "y"}, {"error_z", "z"}})
    << "set ylabel 'orientation (rad)'\n" << lines(c, {{"orientation_error", "angle of R R_des^T"}})
    << "unset multiplot\n";
  // The QP's contact wrenches: forces, one panel per contact.
  const int n = static_cast<int>(r.contact_names.size());
  const int rows = (n + 1) / 2;
  o << png("contact_wrenches.png", 1200, 300 * (rows > 0 ? rows : 1))
    << "set multiplot layout " << (rows > 0 ? rows : 1) << ",2 title 'contact forces f* (N)'\n"
    << "set ylabel 'N'\n";
  for (const auto& name : r.contact_names) {
    o << "set title " << quoted(name) << " noenhanced\n"
      << lines(c, {{name + "_fx", "fx"}, {name + "_fy", "fy"}, {name + "_fz", "fz"}});
  }
  o << "unset title\nunset multiplot\n";
  // Trajectory advancement and the robot's centre of mass against its reference.
  o << png("psi_and_com.png", 900, 900) << "set multiplot layout 3,1 title 'trajectory advancement and robot CoM'\n"
    << "set ylabel 'psi'\n" << lines(c, {{"psi", "psi"}})
    << "set ylabel 'CoM x (m)'\n" << lines(c, {{"robot_com_x", "CoM"}, {"robot_com_des_x", "reference"}})
    << "set ylabel 'CoM z (m)'\n" << lines(c, {{"robot_com_z", "CoM"}, {"robot_com_des_z", "reference"}})
    << "unset multiplot\n";
  // The person's effort with the robot and carrying the box alone.
  o << png("human_torque.png", 900, 450) << "set title \"the person's joint-torque norm\"\n"
    << "set ylabel 'N m'\n"
    << lines(c, {{"human_torque_norm", "with the robot"}, {"human_torque_norm_alone", "carrying alone"}})
    << "unset title\nunset output\n";
  return o.str();
}

const std::vector<std::string> kPlots = {"box_position.png", "box_tracking_error.png",
                                         "contact_wrenches.png", "psi_and_com.png",
                                         "human_torque.png"};

}  // namespace

std::vector<std::string> write_plots(const std::string& dir, const SimReport& r) {
  const fs::path out = dir;
  const fs::path csv = out / "log.csv";
  if (!fs::exists(csv)) throw std::runtime_error(csv.string() + ": no log to plot");
  const fs::path tmp = out / ".plots.tmp";
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  const fs::path gp = out / "plots.gp";
  {
    std::ofstream f(tmp / "plots.gp");
    f << script(fs::absolute(csv), fs::absolute(tmp), r);
    if (!f.flush()) throw std::runtime_error((tmp / "plots.gp").string() + ": write failed");
  }
  // gnuplot's own messages go to a file beside the plots, not to the progress line.
  const std::string gp_path = (tmp / "plots.gp").string();
  const std::string log_path = (tmp / "gnuplot.log").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> argv = {const_cast<char*>("gnuplot"), const_cast<char*>(gp_path.c_str()), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    fs::remove_all(tmp);
    throw std::runtime_error(std::string("plots: cannot run gnuplot (") + std::strerror(spawned) +
                             "); install it (Debian: gnuplot-nox) or pass --no-plots");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream l(log_path);
    std::string first;
    std::getline(l, first);
    fs::remove_all(tmp);
    throw std::runtime_error("plots: gnuplot failed on " + gp.string() + ": " + first);
  }
  std::vector<std::string> made;
  for (const auto& name : kPlots) {
    if (!fs::exists(tmp / name) || fs::file_size(tmp / name) == 0) {
      fs::remove_all(tmp);
      throw std::runtime_error("plots: gnuplot made no " + name);
    }
  }
  for (const auto& name : kPlots) {
    fs::rename(tmp / name, out / name);
    made.push_back((out / name).string());
  }
  // The script, pointing at the plots' final place, for whoever wants to change them.
  {
    std::ofstream f(gp);
    f << script(fs::absolute(csv), fs::absolute(out), r);
  }
  fs::remove_all(tmp);
  return made;
}

}  // namespace ergolift::sim
