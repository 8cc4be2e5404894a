// --plot and --report end to end: the binary is run as a user would run it.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "boomerang/flight/simulation.h"
#include "cli/html_report.h"
#include "cli_runner.h"
#include "plot/flight_figure.h"
#include "plot_test_support.h"
#include "test_problems.h"

namespace boomerang {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::FileBytes;
using testing::kNoTimeLimit;
using testing::ProblemPath;
using testing::RunCli;

fs::path FreshDirectory(const std::string& name) {
  return testing::FreshTestDirectory("boomerang_plot_cli_test_" + name);
}

std::string FourPaperFlights() {
  std::string files;
  for (const char* name : {"paper_standard", "paper_larger_lift", "paper_lower_elevation",
                           "paper_lower_inclination"}) {
    files += ' ';
    files += ProblemPath(std::string(name) + ".toml");
  }
  return files;
}

TEST(PlotCli, SimulateDrawsSeveralFlightsOnOneWholeSvg) {
  BOOMERANG_SKIP_WITHOUT_GNUPLOT();
  const fs::path svg = FreshDirectory("several") / "figure9.svg";
  const CommandResult r = RunCli("simulate" + FourPaperFlights() + " --plot " + svg.string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  // Four flights described, one after the other.
  size_t descriptions = 0;
  for (size_t at = r.out.find("went out"); at != std::string::npos;
       at = r.out.find("went out", at + 1)) {
    ++descriptions;
  }
  EXPECT_EQ(descriptions, 4u) << r.out;
  const std::string bytes = FileBytes(svg.string());
  EXPECT_TRUE(testing::IsWholeSvg(bytes));
  const std::map<char, int> series = testing::SeriesPerPanel(bytes);
  EXPECT_EQ(series.size(), 7u);
  EXPECT_EQ(series.at('a'), 4) << "one curve per flight from above";
  EXPECT_NE(bytes.find("paper_lower_inclination"), std::string::npos);
  // Nothing else was left in the directory (no temporary file).
  EXPECT_EQ(std::distance(fs::directory_iterator(svg.parent_path()), fs::directory_iterator()), 1);
}

TEST(PlotCli, SeveralFilesGiveAJsonArrayOfTheSingleRunsNumbers) {
  const CommandResult r = RunCli("simulate " + ProblemPath("paper_standard.toml") + " " +
                                 ProblemPath("paper_larger_lift.toml") + " --json");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[1]["problem"], "paper_larger_lift");
  EXPECT_EQ(j[1]["flight_time"].get<double>(),
            Simulate(testing::LoadShippedProblem("paper_larger_lift.toml")).flight_time);
  // --csv writes one flight: with two files it is an input error, before any work.
  const CommandResult csv = RunCli("simulate " + ProblemPath("paper_standard.toml") + " " +
                                   ProblemPath("paper_larger_lift.toml") + " --csv /tmp/x.csv");
  EXPECT_EQ(csv.exit_status, 2);
  EXPECT_NE(csv.err.find("--csv"), std::string::npos) << csv.err;
}

TEST(PlotCli, OptimizeWritesAPngAndAReadableSelfContainedReport) {
  BOOMERANG_SKIP_WITHOUT_GNUPLOT();
  const fs::path dir = FreshDirectory("optimize");
  const fs::path png = dir / "answer.png";
  const fs::path html = dir / "answer.html";
  const CommandResult r = RunCli("optimize " + ProblemPath("paper_calm.toml") + kNoTimeLimit +
                                 " --quiet --plot " + png.string() + " --report " + html.string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const std::string png_bytes = FileBytes(png.string());
  ASSERT_TRUE(testing::HasPngSignature(png_bytes));
  EXPECT_EQ(testing::PngSize(png_bytes).first, static_cast<unsigned>(plot::kFlightFigureWidthPx));

  const std::string page = FileBytes(html.string());
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("</html>"), std::string::npos);
  // The answer in the same words as on stdout, the problem file's text, the picture inline with
  // the optimizer's panel (8 panels), and the numbers.
  EXPECT_NE(page.find(cli::HtmlEscaped(r.out)), std::string::npos);
  EXPECT_NE(page.find(cli::HtmlEscaped("[optimize.bounds]")), std::string::npos);
  EXPECT_EQ(page.find("<?xml"), std::string::npos) << "the SVG is inlined without its prolog";
  EXPECT_EQ(testing::SeriesPerPanel(page).size(), 8u);
  EXPECT_NE(page.find("<table>"), std::string::npos);
  // Self-contained: no scripts, no linked style sheets, images or fonts; the only URLs are the
  // SVG namespace names, which are never fetched.
  for (const char* fetch : {"<script", "<link", "src=", "url(", "@import"}) {
    EXPECT_EQ(page.find(fetch), std::string::npos) << fetch;
  }
  std::string rest = page;
  for (const std::string_view ns : {"http://www.w3.org/2000/svg", "http://www.w3.org/1999/xlink"}) {
    for (size_t at = rest.find(ns); at != std::string::npos; at = rest.find(ns)) {
      rest.erase(at, ns.size());
    }
  }
  EXPECT_EQ(rest.find("http"), std::string::npos);
}

// With objective.robust the page carries the nominal-against-robust comparison the command
// prints (small settings: only the page's content is under test).
TEST(PlotCli, RobustReportHasTheComparisonInWords) {
  BOOMERANG_SKIP_WITHOUT_GNUPLOT();
  const fs::path html = FreshDirectory("robust") / "robust.html";
  const CommandResult r =
      RunCli("optimize " + ProblemPath("paper_calm_dispersion.toml") + kNoTimeLimit +
             " --quiet --set objective.robust=true --set objective.robust_samples=2"
             " --set optimize.max_local_iterations=3 --set dispersion.samples=50 --report " +
             html.string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  ASSERT_NE(r.out.find("Robust throw"), std::string::npos) << r.out;
  EXPECT_NE(FileBytes(html.string()).find(cli::HtmlEscaped(r.out)), std::string::npos);
}

TEST(PlotCli, SimulateReportHasEveryFlightsWordsAndNumbers) {
  BOOMERANG_SKIP_WITHOUT_GNUPLOT();
  const fs::path html = FreshDirectory("report") / "figure9.html";
  const CommandResult r = RunCli("simulate" + FourPaperFlights() + " --report " + html.string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const std::string page = FileBytes(html.string());
  // stdout is the four descriptions separated by blank lines; each is in the page.
  size_t start = 0;
  int found = 0;
  while (start < r.out.size()) {
    size_t end = r.out.find("\n\n", start);
    if (end == std::string::npos) end = r.out.size() - 1;
    EXPECT_NE(page.find(cli::HtmlEscaped(r.out.substr(start, end + 1 - start))), std::string::npos);
    ++found;
    start = end + 2;
  }
  EXPECT_EQ(found, 4);
  EXPECT_EQ(testing::SeriesPerPanel(page).at('a'), 4);
}

TEST(PlotCli, WithoutGnuplotTheNumbersArePrintedAndNothingIsWritten) {
  const fs::path dir = FreshDirectory("no_gnuplot");
  const fs::path empty = FreshDirectory("empty_path");
  const fs::path svg = dir / "flight.svg";
  const fs::path html = dir / "flight.html";
  const CommandResult r = RunCli("simulate " + ProblemPath("paper_standard.toml") + " --plot " +
                                     svg.string() + " --report " + html.string(),
                                 "PATH=" + empty.string());
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("gnuplot"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("gnuplot-nox"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("went out"), std::string::npos) << "the numbers are still printed";
  EXPECT_TRUE(fs::is_empty(dir));

  const CommandResult o = RunCli("optimize " + ProblemPath("paper_calm.toml") + kNoTimeLimit +
                                     " --quiet --json --plot " + svg.string(),
                                 "PATH=" + empty.string());
  EXPECT_EQ(o.exit_status, 2);
  EXPECT_NE(o.err.find("gnuplot-nox"), std::string::npos) << o.err;
  EXPECT_TRUE(nlohmann::json::parse(o.out).contains("throw"));
  EXPECT_TRUE(fs::is_empty(dir));
}

// dispersion --plot: one point per used sample, three ellipses, and the numbers even without
// gnuplot.
TEST(PlotCli, DispersionDrawsTheReturnPointsAndTheirEllipses) {
  BOOMERANG_SKIP_WITHOUT_GNUPLOT();
  const fs::path dir = FreshDirectory("dispersion");
  const fs::path svg = dir / "scatter.svg";
  const std::string command = "dispersion " + ProblemPath("paper_calm_dispersion.toml") +
                              " --set dispersion.samples=40 --json --plot " + svg.string();
  const CommandResult r = RunCli(command);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_TRUE(testing::IsWholeSvg(FileBytes(svg.string())));
  const std::string bytes = FileBytes(svg.string());
  for (const char* key : {"1 sigma", "2 sigma", "3 sigma", "return points (40)"}) {
    EXPECT_NE(bytes.find(key), std::string::npos) << key;
  }
  const fs::path empty = FreshDirectory("dispersion_empty_path");
  fs::remove(svg);
  const CommandResult no_gnuplot = RunCli(command, "PATH=" + empty.string());
  EXPECT_EQ(no_gnuplot.exit_status, 2);
  EXPECT_NE(no_gnuplot.err.find("gnuplot-nox"), std::string::npos) << no_gnuplot.err;
  EXPECT_TRUE(nlohmann::json::parse(no_gnuplot.out).is_object());
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(PlotCli, AFailingGnuplotLeavesAnExistingPictureAsItWas) {
  const fs::path fake = FreshDirectory("fake_gnuplot");
  std::ofstream(fake / "gnuplot") << "#!/bin/sh\n"
                                     "printf '<?xml version=\"1.0\"?>\\n<svg' > picture.svg\n"
                                     "echo 'simulated gnuplot failure' >&2\n"
                                     "exit 1\n";
  fs::permissions(fake / "gnuplot", fs::perms::owner_all);
  const fs::path dir = FreshDirectory("kept");
  const fs::path svg = dir / "flight.svg";
  std::ofstream(svg) << "previous picture\n";
  const CommandResult r =
      RunCli("simulate " + ProblemPath("paper_standard.toml") + " --plot " + svg.string(),
             "PATH=" + fake.string() + ":/usr/bin:/bin");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("simulated gnuplot failure"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("went out"), std::string::npos);
  EXPECT_EQ(FileBytes(svg.string()), "previous picture\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

// The signal tests run boomerang with a gnuplot that never returns (first on PATH) and TMPDIR
// in a directory of the test's, so that what is left of the drawing can be seen.
class SleepingGnuplotRun {
 public:
  explicit SleepingGnuplotRun(const std::string& name)
      : fake_(FreshDirectory(name + "_fake")),
        temporary_(FreshDirectory(name + "_tmpdir")),
        output_(FreshDirectory(name + "_output")) {
    testing::WriteSleepingGnuplot(fake_, pid_file());
  }
  ~SleepingGnuplotRun() {
    const pid_t pid = gnuplot_pid();
    if (pid > 0 && !testing::ProcessHasEnded(pid)) ::kill(pid, SIGKILL);
    std::error_code ignored;
    for (const fs::path& dir : {fake_, temporary_, output_}) fs::remove_all(dir, ignored);
  }
  SleepingGnuplotRun(const SleepingGnuplotRun&) = delete;
  SleepingGnuplotRun& operator=(const SleepingGnuplotRun&) = delete;

  // Starts `simulate --plot` and waits until gnuplot runs.
  testing::RunningCli Start() {
    const testing::RunningCli running = testing::StartCli(
        {"simulate", ProblemPath("paper_standard.toml"), "--plot", svg().string()},
        {"PATH=" + fake_.string() + ":/usr/bin:/bin", "TMPDIR=" + temporary_.string()});
    EXPECT_TRUE(testing::WaitForFile(pid_file())) << "the fake gnuplot never started";
    return running;
  }
  fs::path pid_file() const { return fake_ / "gnuplot.pid"; }
  pid_t gnuplot_pid() const { return testing::ReadPid(pid_file()); }
  fs::path svg() const { return output_ / "flight.svg"; }
  const fs::path& temporary() const { return temporary_; }

 private:
  fs::path fake_, temporary_, output_;
};

// Item 6. A first SIGTERM while gnuplot draws: gnuplot is stopped and reaped, its temporary
// directory removed, the numbers were printed, no picture is written, and boomerang exits
// ("interrupted") instead of dying, with the status of an interrupted command, 1 (issue 27: it
// was 2, the status of bad input).
TEST(PlotCli, AFirstSigtermStopsGnuplotAndRemovesItsFiles) {
  SleepingGnuplotRun run("first_sigterm");
  const testing::RunningCli running = run.Start();
  ASSERT_EQ(::kill(running.pid, SIGTERM), 0);
  int wait_status = 0;
  const CommandResult r = testing::FinishCli(running, &wait_status);
  ASSERT_TRUE(WIFEXITED(wait_status)) << "boomerang died by the signal: " << r.err;
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_NE(r.err.find("--plot " + run.svg().string() + " not written: interrupted"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("went out"), std::string::npos);
  EXPECT_TRUE(testing::ProcessHasEnded(run.gnuplot_pid())) << "gnuplot is still running";
  EXPECT_TRUE(fs::is_empty(run.temporary())) << "boomerang-plot.* was left behind";
  EXPECT_FALSE(fs::exists(run.svg()));
}

// A second signal ends boomerang at once, by that signal, and the handler still kills gnuplot
// and removes its directory. boomerang is stopped while both signals are sent, so that they
// arrive together whatever the machine's speed.
TEST(PlotCli, ASecondSignalEndsAtOnceAndStillCleansUp) {
  SleepingGnuplotRun run("second_signal");
  const testing::RunningCli running = run.Start();
  ASSERT_EQ(::kill(running.pid, SIGSTOP), 0);
  ASSERT_EQ(::kill(running.pid, SIGINT), 0);
  ASSERT_EQ(::kill(running.pid, SIGTERM), 0);
  ASSERT_EQ(::kill(running.pid, SIGCONT), 0);
  int wait_status = 0;
  const CommandResult r = testing::FinishCli(running, &wait_status);
  ASSERT_TRUE(WIFSIGNALED(wait_status)) << "exit status " << r.exit_status << ": " << r.err;
  EXPECT_TRUE(WTERMSIG(wait_status) == SIGINT || WTERMSIG(wait_status) == SIGTERM);
  EXPECT_TRUE(testing::WaitUntilProcessHasEnded(run.gnuplot_pid())) << "gnuplot outlived it";
  EXPECT_TRUE(fs::is_empty(run.temporary())) << "boomerang-plot.* was left behind";
  EXPECT_FALSE(fs::exists(run.svg()));
}

// Even SIGKILL, which no handler sees: gnuplot ends with its parent (PR_SET_PDEATHSIG). Its
// directory cannot be removed by anyone then; the test removes it.
TEST(PlotCli, GnuplotEndsWithBoomerangEvenWhenItIsKilled) {
  SleepingGnuplotRun run("sigkill");
  const testing::RunningCli running = run.Start();
  ASSERT_EQ(::kill(running.pid, SIGKILL), 0);
  int wait_status = 0;
  testing::FinishCli(running, &wait_status);
  ASSERT_TRUE(WIFSIGNALED(wait_status) && WTERMSIG(wait_status) == SIGKILL);
  EXPECT_TRUE(testing::WaitUntilProcessHasEnded(run.gnuplot_pid())) << "gnuplot outlived it";
}

// --plot - draws an SVG onto stdout, and the words go to stderr.
TEST(PlotCli, DashPutsTheSvgOnStdout) {
  BOOMERANG_SKIP_WITHOUT_GNUPLOT();
  const CommandResult r = RunCli("simulate " + ProblemPath("paper_standard.toml") + " --plot -");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_TRUE(testing::IsWholeSvg(r.out));
  EXPECT_NE(r.err.find("went out"), std::string::npos) << r.err;
}

// A destination that cannot be written is found before any flight (like a wrong extension).
TEST(PlotCli, AnUnwritableDestinationIsStatus2BeforeAnyWorkAndNamesThePath) {
  const fs::path missing = FreshDirectory("unwritable") / "no_such_dir" / "flight.svg";
  const CommandResult r =
      RunCli("simulate " + ProblemPath("paper_standard.toml") + " --plot " + missing.string());
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("--plot " + missing.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(fs::exists(missing.parent_path()));
}

TEST(PlotCli, AWrongExtensionIsStatus2BeforeAnyWork) {
  const fs::path dir = FreshDirectory("extension");
  const std::vector<std::string> options = {" --plot " + (dir / "flight.pdf").string(),
                                            " --plot " + (dir / "flight").string(),
                                            " --report " + (dir / "flight.txt").string()};
  for (const std::string& option : options) {
    for (const char* command : {"simulate", "optimize"}) {
      std::string arguments = command;
      arguments += ' ';
      arguments += ProblemPath("paper_calm.toml");
      if (std::string_view(command) == "optimize") arguments += " --quiet";
      arguments += option;
      const CommandResult r = RunCli(arguments);
      EXPECT_EQ(r.exit_status, 2) << arguments;
      EXPECT_TRUE(r.out.empty()) << r.out;
      EXPECT_NE(r.err.find(option.find("--plot") != std::string::npos ? ".svg or .png" : ".html"),
                std::string::npos)
          << r.err;
    }
  }
  EXPECT_TRUE(fs::is_empty(dir));
  const CommandResult nan = RunCli("simulate " + ProblemPath("paper_calm.toml") +
                                   " --plot-interval nan --plot " + (dir / "a.svg").string());
  EXPECT_EQ(nan.exit_status, 2);
  EXPECT_NE(nan.err.find("--plot-interval"), std::string::npos) << nan.err;
  EXPECT_TRUE(fs::is_empty(dir));
}

// --plot-interval 0 draws every recorded sample: the data handed to gnuplot are the whole
// trajectory (here 2 ms samples, which resolve the nutation).
TEST(PlotCli, PlotIntervalZeroDrawsEverySample) {
  BOOMERANG_SKIP_WITHOUT_GNUPLOT();
  const fs::path dir = FreshDirectory("interval");
  const std::string base = "simulate " + ProblemPath("paper_standard.toml") +
                           " --set simulation.output_interval=0.002 --plot ";
  ASSERT_EQ(RunCli(base + (dir / "all.svg").string() + " --plot-interval 0").exit_status, 0);
  ASSERT_EQ(RunCli(base + (dir / "thin.svg").string()).exit_status, 0);
  // The height curve (panel d, series 1) of the 2 ms samples has ten times the vertices of the
  // 20 ms one; gnuplot leaves out vertices that land on the previous one's position, which
  // takes the same small share of both, so the ratio stays well above 5.
  auto vertices = [](const std::string& svg) {
    const size_t group = svg.find("<g id=\"gnuplot_plot_1d\"");
    const size_t path = svg.find("<path", group);
    const size_t end = svg.find("</g>", path);
    const std::string d = svg.substr(path, end - path);
    return std::count(d.begin(), d.end(), 'L') + std::count(d.begin(), d.end(), 'M');
  };
  const auto all = vertices(FileBytes((dir / "all.svg").string()));
  const auto thin = vertices(FileBytes((dir / "thin.svg").string()));
  EXPECT_GT(thin, 100);
  EXPECT_GT(all, 5 * thin);
}

}  // namespace
}  // namespace boomerang
