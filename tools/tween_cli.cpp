// tween_cli: the rigid motion between poses of one mesh, as frames or as
// one animated glTF. The driver only: the command line into a
// posetween::scene::job (parse_command_line, the library's one parser of the
// options), run(), its messages, the JSON report and the exit
// status. The job itself (reading, matching, the motion plan, writing)
// is the scene library's (scene/).
//
//   tween_cli P0 P1 [P2 ...] -n FRAMES -o OUTPUT [options]
//
// Exit status: 0 success, 1 failure (input, rigidity, writing), 2 usage,
// 130/143 when interrupted by SIGINT/SIGTERM.

#include <algorithm>
#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#ifdef _WIN32
#include <windows.h>
#include <shellapi.h>
#endif

#include <posetween/scene/command_line.hpp>
#include <posetween/scene/interrupts.hpp>
#include <posetween/scene/job.hpp>

#include "progress_bar.hpp"

namespace {

namespace ps = posetween::scene;

/// Runs the job and reports: messages, the JSON report, the exit code.
int run_and_report(const ps::command_line& s) {
  ps::report report;
  int code = 0;
  {
    tween_cli::progress_bar bar(!s.quiet && !s.json);
    ps::events e;
    e.info = [&](const std::string& m) {
      bar.finish();
      if (!s.quiet) std::cerr << "tween_cli: " << m << '\n';
    };
    e.warning = [&](const std::string& m) {
      bar.finish();
      std::cerr << "tween_cli: warning: " << m << '\n';
    };
    e.progress = [&bar](long done, long total) { bar.update(done, total); };
    e.cancelled = [] { return ps::interrupt_flag().load(); };
    try {
      ps::run(s.j, e, report);
    } catch (const ps::usage_error& x) {
      bar.finish();
      std::cerr << "tween_cli: usage: " << x.what() << "\n(run tween_cli --help for the options)\n";
      report.error = x.what();
      code = x.exit_status();
    } catch (const ps::interrupted_error&) {
      bar.finish();
      report.error = "interrupted by " + ps::signal_name(ps::interrupt_signal());
      std::cerr << "tween_cli: " << *report.error << "; nothing was written\n";
      code = 128 + ps::interrupt_signal();
    } catch (const std::exception& x) {
      bar.finish();
      std::cerr << "tween_cli: error: " << x.what() << '\n';
      report.error = x.what();
      code = 1;
    }
  }
  if (s.json) std::cout << report.to_json(2) << std::endl;
  return code;
}

/// The arguments as UTF-8: on Linux argv itself; on Windows the process's
/// wide command line (argv is in the ANSI code page there, and a file called
/// Jérôme.obj would not survive it).
std::vector<std::string> utf8_arguments(int argc, char** argv) {
#ifdef _WIN32
  (void)argc, (void)argv;
  int n = 0;
  wchar_t** wide = ::CommandLineToArgvW(::GetCommandLineW(), &n);
  std::vector<std::string> out;
  for (int i = 1; wide && i < n; ++i) {
    const int bytes = ::WideCharToMultiByte(CP_UTF8, 0, wide[i], -1, nullptr, 0, nullptr, nullptr);
    std::string s(std::size_t(bytes > 0 ? bytes - 1 : 0), '\0');
    if (bytes > 1) ::WideCharToMultiByte(CP_UTF8, 0, wide[i], -1, s.data(), bytes, nullptr, nullptr);
    out.push_back(std::move(s));
  }
  ::LocalFree(wide);
  return out;
#else
  return std::vector<std::string>(argv + 1, argv + argc);
#endif
}

}  // namespace

int main(int argc, char** argv) {
#ifdef SIGXFSZ
  std::signal(SIGXFSZ, SIG_IGN);      // a file-size limit becomes a write error we report
#endif
  ps::watch_interrupts("tween_cli");  // before any thread: see interrupts.hpp

  const std::vector<std::string> args = utf8_arguments(argc, argv);
  ps::command_line s;
  try {
    s = ps::parse_command_line(args);
  } catch (const ps::usage_error& e) {
    std::cerr << "tween_cli: usage: " << e.what() << "\n(run tween_cli --help for the options)\n";
    if (std::find(args.begin(), args.end(), "--json") != args.end()) {  // the report of a run that did not start
      ps::report report;
      report.error = e.what();
      std::cout << report.to_json(2) << std::endl;
    }
    return e.exit_status();
  }
  if (!s.exit_text.empty()) {  // --help, --version
    std::cout << s.exit_text;
    return 0;
  }
  return run_and_report(s);
}
