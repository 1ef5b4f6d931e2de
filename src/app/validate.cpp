#include "app/validate.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

#ifndef HOULE_SOURCE_DIR
#define HOULE_SOURCE_DIR "."
#endif

namespace houle::app {

namespace {

constexpr int kExitBadInput = 2;
constexpr const char* kPython = "/usr/bin/python3"; // the interpreter with numpy and matplotlib

struct Args {
  std::string name;
  std::vector<std::string> rest;
};

int run(const Args& a) {
  namespace fs = std::filesystem;
  std::string file = a.name;
  std::replace(file.begin(), file.end(), '-', '_');
  const fs::path tools = fs::path(HOULE_SOURCE_DIR) / "python";
  const fs::path dir = tools / "houle_tools" / "validation";
  const fs::path script = dir / (file + ".py");
  if (file.find('/') != std::string::npos || !fs::is_regular_file(script)) {
    std::vector<std::string> known;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".py" && e.path().stem() != "__init__") {
        std::string n = e.path().stem().string();
        std::replace(n.begin(), n.end(), '_', '-');
        known.push_back(n);
      }
    std::sort(known.begin(), known.end());
    fmt::print(stderr, "error: no validation named '{}' in {} (known: {})\n", a.name, dir.string(),
               fmt::join(known, ", "));
    return kExitBadInput;
  }
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  std::vector<std::string> argv{kPython, "-m", "houle_tools.validation." + file};
  if (!ec) {
    argv.push_back("--houle");
    argv.push_back(self.string());
  }
  argv.insert(argv.end(), a.rest.begin(), a.rest.end());
  std::vector<char*> c_argv;
  for (auto& s : argv)
    c_argv.push_back(s.data());
  c_argv.push_back(nullptr);
  const char* old = std::getenv("PYTHONPATH");
  const std::string path = old && *old ? tools.string() + ":" + old : tools.string();
  setenv("PYTHONPATH", path.c_str(), 1);
  execv(kPython, c_argv.data());
  fmt::print(stderr, "error: cannot run {}: {}\n", kPython, std::strerror(errno));
  return kExitBadInput;
}

} // namespace

std::function<std::optional<int>()> add_validate(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand(
      "validate", "Run a validation of validation/ (wave-flume, triangular-jet, solitary, "
                  "focused): its tables and figures "
                  "go to results/; arguments after NAME go to the driver (e.g. --quick)");
  sub->add_option("name", args->name,
                  "Validation name (wave-flume, triangular-jet, solitary, focused)")
      ->required();
  sub->allow_extras();
  sub->prefix_command();
  return [sub, args]() -> std::optional<int> {
    if (!sub->parsed()) return std::nullopt;
    args->rest = sub->remaining();
    return run(*args);
  };
}

} // namespace houle::app
