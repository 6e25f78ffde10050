#include "core/gnuplot_runner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <ios>
#include <optional>
#include <sstream>
#include <system_error>

#include "core/atomic_file.hpp"

extern char** environ;  // NOLINT: the environment gnuplot inherits (posix_spawn's envp)

namespace anomdiff::core {

namespace {

constexpr const char* kOverride = "ANOMDIFF_GNUPLOT";
// gnuplot's stderr, read back for the message; a name no figure uses, never delivered.
constexpr const char* kLog = ".gnuplot-stderr";

bool is_executable_file(const std::filesystem::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
}

// `name` looked up in the directories of $PATH as execvp would (an empty entry is the working
// directory); empty when no directory holds an executable of that name.
std::filesystem::path search_path(const std::string& name) {
  const char* env = std::getenv("PATH");
  const std::string path = env ? env : "/usr/local/bin:/usr/bin:/bin";
  std::size_t from = 0;
  while (from <= path.size()) {
    const std::size_t colon = std::min(path.find(':', from), path.size());
    const std::string entry = path.substr(from, colon - from);
    const std::filesystem::path candidate =
        (entry.empty() ? std::filesystem::path(".") : std::filesystem::path(entry)) / name;
    if (is_executable_file(candidate)) return candidate;
    from = colon + 1;
  }
  return {};
}

// The last line of gnuplot's stderr that says something ("\"fig.gp\" line 3: undefined
// variable: foo"): gnuplot echoes the offending command and a caret before it.
std::string last_message(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t^\r") != std::string::npos) last = line;
  }
  constexpr std::size_t kMax = 300;  // one line on a terminal, not a script dump
  if (last.size() > kMax) last = last.substr(0, kMax) + "...";
  return last;
}

class FileActions {
 public:
  FileActions() { ::posix_spawn_file_actions_init(&actions_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  ~FileActions() { ::posix_spawn_file_actions_destroy(&actions_); }
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_{};
};

// Runs `program script` in `folder`: stdin and stdout /dev/null, stderr into folder/kLog.
// Returns the wait status, or -1 with errno set when the process could not be started.
int spawn_and_wait(const std::filesystem::path& program,
                   const std::filesystem::path& folder,
                   const std::string& script) {
  FileActions actions;
  const std::string log = (folder / kLog).string();
  if (::posix_spawn_file_actions_addchdir_np(actions.get(), folder.c_str()) != 0 ||
      ::posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null", O_RDONLY, 0) !=
          0 ||
      ::posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO, "/dev/null", O_WRONLY, 0) !=
          0 ||
      ::posix_spawn_file_actions_addopen(actions.get(), STDERR_FILENO, log.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644) != 0) {
    return -1;
  }
  std::string program_arg = program.string(), script_arg = script;
  char* argv[] = {program_arg.data(), script_arg.data(), nullptr};
  pid_t pid = 0;
  if (const int rc = ::posix_spawn(&pid, program.c_str(), actions.get(), nullptr, argv, environ);
      rc != 0) {
    errno = rc;
    return -1;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;  // a signal of ours (SIGINT, SIGTERM) interrupts the wait only
  }
  return status;
}

}  // namespace

GnuplotProgram find_gnuplot() {
  const char* env = std::getenv(kOverride);
  if (env != nullptr && *env != '\0') {
    const std::string value = env;
    std::filesystem::path found;
    if (value.find('/') == std::string::npos) {
      found = search_path(value);
    } else if (is_executable_file(value)) {
      found = value;
    }
    return {std::string(kOverride) + "=" + value, found};
  }
  return {"'gnuplot' on PATH", search_path("gnuplot")};
}

GnuplotWorkspace::GnuplotWorkspace() {
  std::filesystem::path base;
  try {
    base = std::filesystem::temp_directory_path();
  } catch (const std::filesystem::filesystem_error& e) {  // its message names no folder
    const char* tmpdir = std::getenv("TMPDIR");
    throw std::ios_base::failure(
        "no temporary folder for gnuplot (TMPDIR=" + std::string(tmpdir ? tmpdir : "") + ")",
        e.code());
  }
  std::string pattern = base / "anomdiff-gnuplot-XXXXXX";
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw std::ios_base::failure("cannot create a temporary folder " + pattern + " for gnuplot",
                                 std::error_code(errno, std::generic_category()));
  }
  folder_ = pattern;
}

GnuplotWorkspace::~GnuplotWorkspace() {
  std::error_code ignored;
  std::filesystem::remove_all(folder_, ignored);
}

void GnuplotWorkspace::write(const std::string& name, std::string_view content) const {
  write_file_atomically(folder_ / name, content);
}

std::string GnuplotWorkspace::run(const std::string& script,
                                  std::span<const std::string> outputs) const {
  const GnuplotProgram gnuplot = find_gnuplot();
  if (gnuplot.path.empty()) return "gnuplot not found (looked for " + gnuplot.looked_for + ")";
  const int status = spawn_and_wait(gnuplot.path, folder_, script);
  if (status < 0) {
    return "cannot run " + gnuplot.path.string() + ": " +
           std::error_code(errno, std::generic_category()).message();
  }
  if (WIFSIGNALED(status)) {
    return "gnuplot (" + gnuplot.path.string() + ") was killed by signal " +
           std::to_string(WTERMSIG(status));
  }
  if (WEXITSTATUS(status) != 0) {
    const std::string said = last_message(folder_ / kLog);
    return "gnuplot (" + gnuplot.path.string() + ") failed (exit status " +
           std::to_string(WEXITSTATUS(status)) + ")" + (said.empty() ? "" : ": " + said);
  }
  for (const std::string& output : outputs) {
    std::error_code ec;
    // An empty PNG is what gnuplot leaves on a full disk: not a figure.
    if (std::filesystem::file_size(folder_ / output, ec) == 0 || ec) {
      return "gnuplot wrote no " + output + " (a full disk?)";
    }
  }
  return "";
}

std::string GnuplotWorkspace::read(const std::string& name) const {
  std::ifstream in(folder_ / name, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  if (!in) throw std::ios_base::failure("cannot read the rendered " + (folder_ / name).string());
  return content.str();
}

std::string render_in(const GnuplotWorkspace& workspace, const GnuplotJob& job) {
  for (const auto& [name, content] : job.data) workspace.write(name, content);
  workspace.write(job.script_name, job.script);
  return workspace.run(job.script_name, job.outputs);
}

std::string keep_gnuplot_sources(const GnuplotJob& job, const std::filesystem::path& dir) {
  if (!dir.empty()) std::filesystem::create_directories(dir);
  std::string names;
  for (const auto& [name, content] : job.data) {
    write_file_atomically(dir / name, content);
    names += name + ", ";
  }
  write_file_atomically(dir / job.script_name, job.script);
  names += job.script_name;
  const std::string where = dir.empty() ? std::string(".") : dir.string();
  return "the data and the script are in " + where + " (" + names + ")";
}

GnuplotResult render_gnuplot(const std::filesystem::path& dir,
                             const GnuplotJob& job,
                             bool keep_sources) {
  GnuplotResult result;
  std::string why;
  std::optional<GnuplotWorkspace> workspace;
  try {
    workspace.emplace();
  } catch (const std::exception& e) {
    // No private folder ($TMPDIR missing or unwritable): no figure, but the data and the script
    // still go beside the output. A failure to write the data (a full disk) is thrown, as any
    // other.
    why = e.what();
  }
  if (workspace) {
    why = render_in(*workspace, job);
    if (why.empty()) {
      if (!dir.empty()) std::filesystem::create_directories(dir);
      for (const std::string& output : job.outputs) {
        write_file_atomically(dir / output, workspace->read(output));
      }
      if (keep_sources) static_cast<void>(keep_gnuplot_sources(job, dir));
      result.ok = true;
      return result;
    }
    workspace.reset();
  }
  // A figure left from an earlier drawing would sit beside data it does not show: gone, when it
  // is a plain file of its own (a symlink or a device is not ours to remove).
  for (const std::string& output : job.outputs) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(std::filesystem::symlink_status(dir / output, ec))) {
      std::filesystem::remove(dir / output, ec);
    }
  }
  try {
    result.error = why + "; " + keep_gnuplot_sources(job, dir);
  } catch (const std::exception& e) {
    result.error = why + "; keeping the data and the script failed: " + e.what();
  }
  return result;
}

}  // namespace anomdiff::core
