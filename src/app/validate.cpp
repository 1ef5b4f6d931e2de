#include "app/validate.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <memory>
#include <optional>
#include <string>
#include <unistd.h>
#include <vector>

namespace houle::app {

namespace {

namespace fs = std::filesystem;

constexpr int kExitBadInput = 2;
constexpr const char* kPython = "/usr/bin/python3"; // the interpreter with numpy and matplotlib

struct Args {
  std::string tools;
  std::string name;
  std::vector<std::string> rest;
};

/// Whether `dir` holds the drivers: dir/houle_tools/validation/.
bool holds_tools(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "houle_tools" / "validation", ec);
}

/// The folder of the Python tools (the one holding the package houle_tools), in this order:
/// --tools, $HOULE_TOOLS, PREFIX/share/houle/python of an install (this executable in PREFIX/bin),
/// and the link `python` that CMake puts next to the executable in a build folder. A folder named
/// by --tools or HOULE_TOOLS must hold the tools; nothing found is an error naming every place
/// looked in. Returns std::nullopt after printing the error.
std::optional<fs::path> find_tools(const Args& a, const fs::path& self) {
  const auto refuse = [](const std::string& what, const fs::path& dir) {
    fmt::print(stderr,
               "error: {} {}: no houle_tools/validation/ there (give the folder that holds the "
               "package houle_tools: python/ of the source tree, or share/houle/python of an "
               "install; docs/running.md)\n",
               what, dir.string());
    return std::optional<fs::path>{};
  };
  if (!a.tools.empty())
    return holds_tools(a.tools) ? std::optional<fs::path>(fs::absolute(a.tools))
                                : refuse("--tools", a.tools);
  if (const char* env = std::getenv("HOULE_TOOLS"); env && *env)
    return holds_tools(env) ? std::optional<fs::path>(fs::absolute(env))
                            : refuse("HOULE_TOOLS =", env);
  std::vector<fs::path> looked;
  if (!self.empty()) {
    const fs::path bin = self.parent_path();
    for (const fs::path& dir : {bin.parent_path() / "share" / "houle" / "python", bin / "python"}) {
      if (holds_tools(dir)) return dir;
      looked.push_back(dir);
    }
  }
  std::vector<std::string> names;
  for (const auto& p : looked)
    names.push_back(p.string());
  fmt::print(stderr,
             "error: cannot find the Python tools (the folder holding houle_tools/validation/): "
             "no --tools, no HOULE_TOOLS, nothing at {}; pass --tools DIR or set HOULE_TOOLS=DIR, "
             "DIR the python/ folder of the source tree (docs/running.md)\n",
             names.empty() ? std::string("(this executable's path is unknown)")
                           : fmt::format("{}", fmt::join(names, " or ")));
  return std::nullopt;
}

int run(const Args& a) {
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec); // empty when unknown
  if (ec) self.clear();
  const auto tools = find_tools(a, self);
  if (!tools) return kExitBadInput;
  std::string module = a.name;
  std::replace(module.begin(), module.end(), '-', '_');
  const fs::path dir = *tools / "houle_tools" / "validation";
  const bool name_ok = !module.empty() && module[0] != '_' &&
                       module.find_first_of("/.") == std::string::npos &&
                       fs::is_regular_file(dir / (module + ".py"), ec);
  if (!name_ok) {
    std::vector<std::string> known;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string stem = e.path().stem().string();
      if (e.path().extension() == ".py" && !stem.starts_with("_")) {
        std::string n = stem;
        std::replace(n.begin(), n.end(), '_', '-');
        known.push_back(n);
      }
    }
    std::sort(known.begin(), known.end());
    fmt::print(stderr, "error: no validation named '{}' in {} (known: {})\n", a.name, dir.string(),
               fmt::join(known, ", "));
    return kExitBadInput;
  }
  // The driver runs as a module of the package, which PYTHONPATH makes importable.
  std::vector<std::string> argv{kPython, "-m", "houle_tools.validation." + module};
  if (!self.empty()) {
    argv.push_back("--houle");
    argv.push_back(self.string());
  }
  argv.insert(argv.end(), a.rest.begin(), a.rest.end());
  std::vector<char*> c_argv;
  for (auto& s : argv)
    c_argv.push_back(s.data());
  c_argv.push_back(nullptr);
  const char* old = std::getenv("PYTHONPATH");
  const std::string path = old && *old ? tools->string() + ":" + old : tools->string();
  setenv("PYTHONPATH", path.c_str(), 1);
  execv(kPython, c_argv.data());
  fmt::print(stderr, "error: cannot run {}: {}\n", kPython, std::strerror(errno));
  return kExitBadInput;
}

} // namespace

std::function<std::optional<int>()> add_validate(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand(
      "validate", "Run a validation driver of the Python tools (wave-flume, triangular-jet, "
                  "solitary, focused): its tables and figures go to results/; arguments after "
                  "NAME go to the driver (e.g. --quick)");
  sub->add_option("--tools", args->tools,
                  "Folder holding the package houle_tools (default: $HOULE_TOOLS, then "
                  "PREFIX/share/houle/python, then the build folder's python link)");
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
