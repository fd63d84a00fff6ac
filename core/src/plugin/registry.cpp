#include "ukms/plugin/registry.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cxxabi.h>
#include <fstream>
#include <system_error>
#include <vector>  // before boost/dll (Boost 1.74 misses it with std::filesystem)

#define BOOST_DLL_USE_STD_FS
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include "ukms/plugin/abi.hpp"

#ifndef UKMS_COMPILED_PLUGIN_DIR
#define UKMS_COMPILED_PLUGIN_DIR "/usr/local/lib/ukms/plugins"
#endif

namespace fs = std::filesystem;

namespace ukms {

struct Registry::Library {
  boost::dll::shared_library library;  // never copied: a copy would re-open the file
};

namespace {

using InfoFn = const ukms_plugin_info*() noexcept;
using EntryFn = int(PluginRegistrar*, char*, std::size_t) noexcept;

std::string describe_toolchain_mismatch(const ukms_toolchain& plugin, const ukms_toolchain& host) {
  auto field = [](const char* name, long p, long h) {
    return std::string(name) + " is " + std::to_string(p) + " in the plugin, " + std::to_string(h) +
           " in the host";
  };
  if (plugin.cxx11_abi != host.cxx11_abi)
    return field("_GLIBCXX_USE_CXX11_ABI", plugin.cxx11_abi, host.cxx11_abi);
  if (plugin.glibcxx_release > host.glibcxx_release)
    return field("_GLIBCXX_RELEASE", plugin.glibcxx_release, host.glibcxx_release) +
           " (a plugin may not need a newer libstdc++ than the host)";
  if (plugin.debug_containers != host.debug_containers)
    return field("_GLIBCXX_DEBUG", plugin.debug_containers, host.debug_containers);
  if (plugin.pointer_size != host.pointer_size)
    return field("pointer size", plugin.pointer_size, host.pointer_size);
  if (plugin.eigen_world != host.eigen_world || plugin.eigen_major != host.eigen_major ||
      plugin.eigen_minor != host.eigen_minor)
    return "Eigen is " + std::to_string(plugin.eigen_world) + "." + std::to_string(plugin.eigen_major) +
           "." + std::to_string(plugin.eigen_minor) + " in the plugin, " + std::to_string(host.eigen_world) +
           "." + std::to_string(host.eigen_major) + "." + std::to_string(host.eigen_minor) + " in the host";
  if (plugin.eigen_max_align != host.eigen_max_align)
    return field("EIGEN_MAX_STATIC_ALIGN_BYTES", plugin.eigen_max_align, host.eigen_max_align);
  if (plugin.max_joints != host.max_joints)
    return field("kMaxJoints", plugin.max_joints, host.max_joints);
  return {};
}

bool valid_id(std::string_view id) {
  if (id.empty() || id.size() > 128) return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
  });
}

std::string copy_c_string(const char* s, std::size_t max = 1024) {
  if (!s) return {};
  std::size_t n = 0;
  while (n < max && s[n] != '\0') ++n;
  return std::string(s, n);
}

// A plugin must be an ELF shared object; anything else is refused before dlopen,
// with a reason a user can act on. Empty when the file looks loadable.
std::string check_elf_shared_object(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char header[18] = {};
  in.read(reinterpret_cast<char*>(header), sizeof header);
  if (in.gcount() < static_cast<std::streamsize>(sizeof header) || header[0] != 0x7f ||
      header[1] != 'E' || header[2] != 'L' || header[3] != 'F')
    return "not a shared library: the file does not start with the ELF magic (a text file, "
           "a script, or a truncated download?)";
  const bool little_endian = header[5] == 1;
  const unsigned type = little_endian ? header[16] | (header[17] << 8) : (header[16] << 8) | header[17];
  constexpr unsigned kSharedObject = 3;  // ET_DYN
  if (type != kSharedObject)
    return "not a shared library: an ELF file of type " + std::to_string(type) +
           " (an object file or an executable; plugins are MODULE libraries)";
  return {};
}

// Boost wraps the loader's text as "...load() failed (dlerror system message: TEXT):
// <errno text>"; the user needs TEXT, with C++ symbol names demangled and a hint.
std::string describe_load_failure(const std::string& what) {
  std::string text = what;
  const std::string marker = "dlerror system message: ";
  if (auto b = what.find(marker); b != std::string::npos) {
    const auto e = what.rfind("): ");
    text = what.substr(b + marker.size(), e != std::string::npos && e > b ? e - b - marker.size()
                                                                          : std::string::npos);
  }
  const std::string undefined = "undefined symbol: ";
  if (auto u = text.find(undefined); u != std::string::npos) {
    const std::size_t start = u + undefined.size();
    std::size_t end = start;
    while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end])) && text[end] != ',') ++end;
    const std::string symbol = text.substr(start, end - start);
    int status = 0;
    char* plain = abi::__cxa_demangle(symbol.c_str(), nullptr, nullptr, &status);
    if (status == 0 && plain) text.insert(end, " (" + std::string(plain) + ")");
    std::free(plain);
    text += "; link the plugin with -Wl,-z,defs (ukms_add_plugin does) to find this at build time";
  }
  return text;
}

}  // namespace

std::string_view to_string(PluginState s) {
  switch (s) {
    case PluginState::loaded: return "loaded";
    case PluginState::rejected: return "rejected";
    case PluginState::failed: return "failed";
    case PluginState::shadowed: return "shadowed";
  }
  return "?";
}

static void register_core_types(PluginRegistrar& r) {
  r.add_object_type({std::string(Group::kTypeId), "Group", "Geometry",
                     "A node whose children move together"},
                    [] { return ObjectPtr(std::make_unique<Group>()); });
}

Registry::Registry() { add_builtin("ukms.core", &register_core_types); }

Registry::~Registry() {
  // Plugin-made objects first, then the code that made them.
  exporters_.clear();
  solvers_.clear();
  object_types_.clear();
  libraries_.clear();
}

PluginRecord& Registry::commit(PluginRecord record, PluginRegistrar& staged, std::shared_ptr<Library> lib) {
  // Ids must be new across every loaded plugin: check all before taking any.
  bool clashed = false;
  auto clash = [&](std::string_view id) -> std::string {
    std::string owner = provider_of(id);
    if (!owner.empty()) clashed = true;
    return owner;
  };
  for (auto& t : staged.object_types())
    if (auto owner = clash(t.info.type_id); !owner.empty()) {
      record.state = PluginState::failed;
      record.reason = "object type '" + t.info.type_id + "' is already provided by plugin '" + owner + "'";
    }
  for (auto& s : staged.solvers())
    if (auto owner = clash(s->id()); !owner.empty()) {
      record.state = PluginState::failed;
      record.reason = "solver '" + std::string(s->id()) + "' is already provided by plugin '" + owner + "'";
    }
  for (auto& e : staged.exporters())
    if (auto owner = clash(e->id()); !owner.empty()) {
      record.state = PluginState::failed;
      record.reason = "exporter '" + std::string(e->id()) + "' is already provided by plugin '" + owner + "'";
    }
  if (clashed) {
    // The staged objects are plugin code: destroy them while `lib` still holds it.
    staged.object_types().clear();
    staged.solvers().clear();
    staged.exporters().clear();
    record.state = PluginState::failed;
    records_.push_back(std::move(record));
    return records_.back();
  }
  for (auto& t : staged.object_types()) {
    record.object_types.push_back(t.info.type_id);
    object_types_.push_back(std::make_unique<ObjectType>(ObjectType{t.info, t.create, record.id}));
  }
  for (auto& s : staged.solvers()) {
    record.solvers.emplace_back(s->id());
    solvers_.emplace_back(std::move(s), record.id);
  }
  for (auto& e : staged.exporters()) {
    record.exporters.emplace_back(e->id());
    exporters_.emplace_back(std::move(e), record.id);
  }
  if (lib) libraries_.push_back(std::move(lib));
  record.state = PluginState::loaded;
  record.reason.clear();
  records_.push_back(std::move(record));
  return records_.back();
}

const PluginRecord& Registry::add_builtin(std::string id, void (*register_fn)(PluginRegistrar&)) {
  PluginRecord record;
  record.id = std::move(id);
  record.version = "built-in";
  PluginRegistrar staged;
  char error[1024] = {0};
  if (detail::run_plugin_entry(register_fn, &staged, error, sizeof error) != 0) {
    record.state = PluginState::failed;
    record.reason = "register function failed: " + std::string(error);
    records_.push_back(std::move(record));
    return records_.back();
  }
  return commit(std::move(record), staged, nullptr);
}

const PluginRecord& Registry::load(const fs::path& file) {
  PluginRecord record;
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(fs::absolute(file, ec), ec);
  record.path = ec ? file : canonical;
  auto finish = [&](PluginState state, std::string reason) -> const PluginRecord& {
    record.state = state;
    record.reason = std::move(reason);
    records_.push_back(std::move(record));
    return records_.back();
  };
  if (!fs::is_regular_file(record.path, ec)) return finish(PluginState::failed, "not a regular file");
  for (const PluginRecord& r : records_)
    if (r.state == PluginState::loaded && r.path == record.path)
      return finish(PluginState::shadowed, "the same file is already loaded");

  if (std::string why = check_elf_shared_object(record.path); !why.empty())
    return finish(PluginState::rejected, std::move(why));

  auto lib = std::make_shared<Library>();
  try {
    // rtld_now: unresolved symbols fail here, not at the first call.
    lib->library.load(record.path, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    return finish(PluginState::failed, "cannot load: " + describe_load_failure(e.what()));
  }
  if (!lib->library.has("ukms_plugin_info_v1"))
    return finish(PluginState::rejected, "not a UKMS plugin: no ukms_plugin_info_v1 symbol");
  const ukms_plugin_info* info = lib->library.get<InfoFn>("ukms_plugin_info_v1")();
  if (!info) return finish(PluginState::rejected, "ukms_plugin_info_v1 returned no information");
  if (info->abi_major != UKMS_ABI_MAJOR)
    return finish(PluginState::rejected,
                  "built for plugin ABI " + std::to_string(info->abi_major) + "." +
                      std::to_string(info->abi_minor) + ", this host has ABI " +
                      std::to_string(UKMS_ABI_MAJOR) + "." + std::to_string(UKMS_ABI_MINOR) +
                      ": rebuild the plugin against this SDK");
  if (info->abi_minor > UKMS_ABI_MINOR || info->struct_size < sizeof(ukms_plugin_info))
    return finish(PluginState::rejected,
                  "built for a newer plugin ABI (" + std::to_string(info->abi_major) + "." +
                      std::to_string(info->abi_minor) + ") than this host (" +
                      std::to_string(UKMS_ABI_MAJOR) + "." + std::to_string(UKMS_ABI_MINOR) + ")");
  // Same ABI major: the layout of the info is known, so the id names the culprit.
  record.id = copy_c_string(info->id, 129);
  record.version = copy_c_string(info->version);
  record.description = copy_c_string(info->description);
  if (std::string why = describe_toolchain_mismatch(info->toolchain, current_toolchain()); !why.empty())
    return finish(PluginState::rejected,
                  "toolchain mismatch: " + why + "; rebuild the plugin with the host's compiler settings");
  if (!valid_id(record.id))
    return finish(PluginState::rejected, "plugin id '" + record.id + "' is empty or has characters "
                                         "other than letters, digits, '.', '_' and '-'");
  for (const PluginRecord& r : records_)
    if (r.state == PluginState::loaded && r.id == record.id)
      return finish(PluginState::shadowed, "plugin id '" + record.id + "' is already provided by " +
                                               (r.path.empty() ? std::string("the host") : r.path.string()));
  if (!lib->library.has("ukms_plugin_entry_v1"))
    return finish(PluginState::rejected, "no ukms_plugin_entry_v1 symbol (declare the plugin with UKMS_PLUGIN)");

  PluginRegistrar staged;
  char error[1024] = {0};
  const int rc = lib->library.get<EntryFn>("ukms_plugin_entry_v1")(&staged, error, sizeof error);
  if (rc != 0) {
    error[sizeof error - 1] = '\0';
    // `staged` holds plugin-made objects: it dies before `lib` (declared after it).
    return finish(PluginState::failed, "entry function failed: " + std::string(error));
  }
  return commit(std::move(record), staged, std::move(lib));
}

std::vector<fs::path> Registry::default_directories() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("UKMS_PLUGIN_PATH")) {
    std::string list = env;
    std::size_t start = 0;
    while (start <= list.size()) {
      std::size_t end = list.find(':', start);
      if (end == std::string::npos) end = list.size();
      if (end > start) dirs.emplace_back(list.substr(start, end - start));
      start = end + 1;
    }
  }
  if (const char* data = std::getenv("XDG_DATA_HOME"); data && *data)
    dirs.push_back(fs::path(data) / "ukms" / "plugins");
  else if (const char* home = std::getenv("HOME"); home && *home)
    dirs.push_back(fs::path(home) / ".local" / "share" / "ukms" / "plugins");
  std::error_code ec;
  fs::path exe = boost::dll::program_location(ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "lib" / "ukms" / "plugins");
  dirs.emplace_back(UKMS_COMPILED_PLUGIN_DIR);
  return dirs;
}

std::vector<PluginRecord> Registry::discover(const PluginSearch& search) {
  const std::size_t first = records_.size();
  std::vector<fs::path> seen_dirs;
  auto scan = [&](const fs::path& dir) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(dir, ec);
    if (ec || !fs::is_directory(canonical, ec)) return;
    if (std::find(seen_dirs.begin(), seen_dirs.end(), canonical) != seen_dirs.end()) return;
    seen_dirs.push_back(canonical);
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(canonical, ec))
      if (entry.path().extension() == ".so" && entry.is_regular_file(ec)) files.push_back(entry.path());
    std::sort(files.begin(), files.end());  // deterministic order
    for (const fs::path& f : files) load(f);
  };
  for (const fs::path& f : search.files) load(f);
  for (const fs::path& d : search.directories) scan(d);
  if (search.default_locations)
    for (const fs::path& d : default_directories()) scan(d);
  return {records_.begin() + static_cast<std::ptrdiff_t>(first), records_.end()};
}

std::vector<const Registry::ObjectType*> Registry::object_types() const {
  std::vector<const ObjectType*> out;
  for (const auto& t : object_types_) out.push_back(t.get());
  return out;
}

const Registry::ObjectType* Registry::object_type(std::string_view type_id) const {
  for (const auto& t : object_types_)
    if (t->info.type_id == type_id) return t.get();
  return nullptr;
}

Expected<ObjectPtr> Registry::create_object(std::string_view type_id) const {
  const ObjectType* t = object_type(type_id);
  if (!t) return Error{"no loaded plugin provides object type '" + std::string(type_id) + "'"};
  ObjectPtr object;
  try {
    object = t->create();
  } catch (const std::exception& e) {
    return Error{"creating a '" + std::string(type_id) + "' failed: " + e.what()};
  } catch (...) {
    return Error{"creating a '" + std::string(type_id) + "' failed"};
  }
  if (!object) return Error{"the factory of '" + std::string(type_id) + "' returned nothing"};
  if (object->type_id() != type_id)
    return Error{"the factory of '" + std::string(type_id) + "' made a '" +
                 std::string(object->type_id()) + "'"};
  return object;
}

std::vector<const IkSolver*> Registry::solvers() const {
  std::vector<const IkSolver*> out;
  for (const auto& [s, plugin] : solvers_) out.push_back(s.get());
  return out;
}

const IkSolver* Registry::solver(std::string_view id) const {
  for (const auto& [s, plugin] : solvers_)
    if (s->id() == id) return s.get();
  return nullptr;
}

std::vector<const IkSolver*> Registry::solvers_for(const Chain& chain,
                                                   std::span<const std::string> preferred) const {
  std::vector<const IkSolver*> out;
  auto consider = [&](const IkSolver* s) {
    if (s && std::find(out.begin(), out.end(), s) == out.end() && s->supports(chain).yes) out.push_back(s);
  };
  for (const std::string& id : preferred) consider(solver(id));
  for (SolverKind kind : {SolverKind::analytic, SolverKind::numeric})
    for (const auto& [s, plugin] : solvers_)
      if (s->kind() == kind) consider(s.get());
  return out;
}

std::vector<const Exporter*> Registry::exporters() const {
  std::vector<const Exporter*> out;
  for (const auto& [e, plugin] : exporters_) out.push_back(e.get());
  return out;
}

const Exporter* Registry::exporter(std::string_view id) const {
  for (const auto& [e, plugin] : exporters_)
    if (e->id() == id) return e.get();
  return nullptr;
}

std::string Registry::provider_of(std::string_view id) const {
  for (const auto& t : object_types_)
    if (t->info.type_id == id) return t->plugin_id;
  for (const auto& [s, plugin] : solvers_)
    if (s->id() == id) return plugin;
  for (const auto& [e, plugin] : exporters_)
    if (e->id() == id) return plugin;
  return {};
}

}  // namespace ukms
