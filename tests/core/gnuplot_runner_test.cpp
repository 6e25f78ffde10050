// The shared gnuplot runner (core/gnuplot_runner.hpp): a missing gnuplot is named as such (not
// "exit status 32512"), a failing one by its exit status and last message, an empty output as
// what a full disk leaves; in every failure the data and the script are kept beside the
// requested output and the message says where; a drawn figure arrives whole, through a symlink
// (the link stays). gnuplot is replaced by $ANOMDIFF_GNUPLOT, an empty PATH, or a small shell
// script standing in for it, so that the failures are tested on any machine.
#include "core/gnuplot_runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "tests/testing/scoped_env.hpp"
#include "tests/testing/temp_dir_test.hpp"

namespace anomdiff::core {
namespace {

namespace fs = std::filesystem;

using testing::ScopedEnv;

class GnuplotRunner : public testing::TempDirTest {
 protected:
  // An executable shell script standing in for gnuplot.
  fs::path fake_gnuplot(const std::string& body) const {
    const fs::path exe = dir_ / "fake-gnuplot";
    std::ofstream(exe) << "#!/bin/sh\n" << body << "\n";
    fs::permissions(exe, fs::perms::owner_all);
    return exe;
  }
  static GnuplotJob job() {
    GnuplotJob j;
    j.script_name = "line.gp";
    j.script = "set terminal png size 200,100\nset output 'line.png'\nplot 'line.dat' with lines\n";
    j.data = {{"line.dat", "0 0\n1 1\n"}};
    j.outputs = {"line.png"};
    return j;
  }
  void expect_sources_kept(const GnuplotResult& r, const fs::path& out) const {
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(read(out / "line.dat"), "0 0\n1 1\n");
    EXPECT_EQ(read(out / "line.gp"), job().script);
    EXPECT_FALSE(fs::exists(out / "line.png"));
    EXPECT_NE(
        r.error.find("the data and the script are in " + out.string() + " (line.dat, line.gp)"),
        std::string::npos)
        << r.error;
    EXPECT_EQ(r.error.find('\n'), std::string::npos) << "one line: " << r.error;
  }
};

TEST_F(GnuplotRunner, AnOverrideThatDoesNotExistIsNotFound) {
  const ScopedEnv env("ANOMDIFF_GNUPLOT", (dir_ / "no-such-gnuplot").string());
  const GnuplotProgram p = find_gnuplot();
  EXPECT_TRUE(p.path.empty());
  EXPECT_EQ(p.looked_for, "ANOMDIFF_GNUPLOT=" + (dir_ / "no-such-gnuplot").string());
  const GnuplotResult r = render_gnuplot(dir_ / "out", job());
  EXPECT_EQ(r.error.rfind("gnuplot not found (looked for ANOMDIFF_GNUPLOT=", 0), 0u) << r.error;
  expect_sources_kept(r, dir_ / "out");
}

TEST_F(GnuplotRunner, AnEmptyPathIsNotFoundAndNoExitStatus32512) {
  const ScopedEnv env("ANOMDIFF_GNUPLOT", std::nullopt);
  fs::create_directories(dir_ / "empty");
  const ScopedEnv path("PATH", (dir_ / "empty").string());
  const GnuplotResult r = render_gnuplot(dir_ / "out", job());
  EXPECT_EQ(r.error.rfind("gnuplot not found (looked for 'gnuplot' on PATH)", 0), 0u) << r.error;
  EXPECT_EQ(r.error.find("exit status"), std::string::npos);  // was "exit status 32512"
  expect_sources_kept(r, dir_ / "out");
}

TEST_F(GnuplotRunner, AFailingGnuplotIsNamedWithItsStatusAndLastMessage) {
  const fs::path fake = fake_gnuplot(
      "echo 'plot x' >&2\necho '   ^' >&2\necho '\"line.gp\" line 3: no data' >&2\n"
      "exit 3");
  const ScopedEnv env("ANOMDIFF_GNUPLOT", fake.string());
  const GnuplotResult r = render_gnuplot(dir_ / "out", job());
  EXPECT_NE(r.error.find("failed (exit status 3): \"line.gp\" line 3: no data"), std::string::npos)
      << r.error;
  expect_sources_kept(r, dir_ / "out");
}

TEST_F(GnuplotRunner, AnEmptyOutputIsNotAFigure) {
  // What gnuplot leaves on a full disk: exit 0 and an empty PNG.
  const ScopedEnv env("ANOMDIFF_GNUPLOT", fake_gnuplot(": > line.png").string());
  // A figure of an earlier drawing goes: it would sit beside data it does not show.
  fs::create_directories(dir_ / "out");
  std::ofstream(dir_ / "out" / "line.png") << "stale";
  const GnuplotResult r = render_gnuplot(dir_ / "out", job());
  EXPECT_NE(r.error.find("gnuplot wrote no line.png"), std::string::npos) << r.error;
  expect_sources_kept(r, dir_ / "out");
}

TEST_F(GnuplotRunner, NoPrivateFolderIsNoFigureButTheSourcesStay) {
  const ScopedEnv tmp("TMPDIR", (dir_ / "no-such-tmp").string());
  const GnuplotResult r = render_gnuplot(dir_ / "out", job());
  EXPECT_NE(r.error.find("no-such-tmp"), std::string::npos) << r.error;
  expect_sources_kept(r, dir_ / "out");
}

TEST_F(GnuplotRunner, RunsInThePrivateFolderAndDeliversThroughASymlink) {
  // The stand-in checks that the script and its data sit in its working directory.
  const ScopedEnv env("ANOMDIFF_GNUPLOT",
                      fake_gnuplot("test -f \"$1\" && test -f line.dat && "
                                   "printf 'PNG-of-%s' \"$(basename \"$PWD\")\" > line.png")
                          .string());
  fs::create_directories(dir_ / "out");
  std::ofstream(dir_ / "elsewhere.png") << "old";
  fs::create_symlink(dir_ / "elsewhere.png", dir_ / "out" / "line.png");
  const GnuplotResult r = render_gnuplot(dir_ / "out", job());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(fs::is_symlink(dir_ / "out" / "line.png"));
  EXPECT_EQ(read(dir_ / "elsewhere.png").rfind("PNG-of-anomdiff-gnuplot-", 0), 0u);
  EXPECT_EQ(read(dir_ / "out" / "line.dat"), "0 0\n1 1\n");  // kept for redrawing
  // Nothing left in the workspace's parent beyond what was there.
  for (const auto& e : fs::directory_iterator(dir_ / "out")) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
}

TEST_F(GnuplotRunner, ARealGnuplotDrawsAPng) {
  const ScopedEnv env("ANOMDIFF_GNUPLOT", std::nullopt);
  if (find_gnuplot().path.empty()) GTEST_SKIP() << "no gnuplot on PATH";
  const GnuplotResult r = render_gnuplot(dir_, job(), false);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(read(dir_ / "line.png").substr(1, 3), "PNG");
  EXPECT_FALSE(fs::exists(dir_ / "line.dat"));  // keep_sources = false
}

}  // namespace
}  // namespace anomdiff::core
