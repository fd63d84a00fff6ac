// ukms plugins [--inspect FILE]: what is loaded, what each plugin provides, and
// every rejected candidate with its reason. Exits 0 even when candidates fail;
// --inspect exits 4 when its file does not load.
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"

namespace ukms::cli {
namespace {

nlohmann::json to_json(const PluginRecord& r) {
  return {{"path", r.path.string()},   {"state", std::string(to_string(r.state))},
          {"reason", r.reason},        {"id", r.id},
          {"version", r.version},      {"description", r.description},
          {"object_types", r.object_types}, {"solvers", r.solvers},
          {"exporters", r.exporters}};
}

void print_text(std::ostream& out, std::span<const PluginRecord> records) {
  for (const PluginRecord& r : records) {
    out << to_string(r.state) << "  " << (r.id.empty() ? "?" : r.id);
    if (!r.version.empty()) out << " " << r.version;
    out << "  " << (r.path.empty() ? "(built in)" : r.path.string()) << "\n";
    if (r.state != PluginState::loaded) {
      out << "    reason: " << r.reason << "\n";
      continue;
    }
    if (!r.description.empty()) out << "    " << r.description << "\n";
    auto list = [&](const char* what, const std::vector<std::string>& ids) {
      if (ids.empty()) return;
      out << "    " << what << ":";
      for (const auto& id : ids) out << " " << id;
      out << "\n";
    };
    list("object types", r.object_types);
    list("solvers", r.solvers);
    list("exporters", r.exporters);
  }
}

}  // namespace

int run_plugins(Context& ctx) {
  if (!ctx.args.positional.empty()) {
    *ctx.err << ctx.program << ": unexpected argument '" << ctx.args.positional[0] << "'\n";
    return kExitUsage;
  }
  if (auto file = ctx.args.value("--inspect")) {
    const PluginRecord& r = ctx.registry->load(*file);
    if (ctx.json) *ctx.out << to_json(r).dump(2) << "\n";
    else print_text(*ctx.out, {&r, 1});
    return r.state == PluginState::loaded ? kExitOk : kExitPlugin;
  }
  if (int rc = ctx.load_plugins(); rc != kExitOk) return rc;
  if (ctx.json) {
    nlohmann::json all = nlohmann::json::array();
    for (const PluginRecord& r : ctx.registry->plugins()) all.push_back(to_json(r));
    *ctx.out << nlohmann::json{{"plugins", all}}.dump(2) << "\n";
  } else {
    print_text(*ctx.out, ctx.registry->plugins());
  }
  return kExitOk;
}

}  // namespace ukms::cli
