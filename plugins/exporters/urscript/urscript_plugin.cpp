// The urscript exporter plugin.
#include <memory>

#include "urscript_writer.hpp"
#include "ukms/plugin/abi.hpp"
#include "ukms/plugin/registrar.hpp"

namespace {

class UrScriptExporter final : public ukms::Exporter {
  std::string_view do_id() const override { return "urscript"; }
  std::string_view do_label() const override { return "Universal Robots URScript (.script)"; }
  std::vector<std::string> do_extensions() const override { return {".script"}; }
  ukms::Expected<std::vector<ukms::ExportedFile>> do_write(
      const ukms::Program& program, const ukms::ExportOptions& options) const override {
    return ukms::ur::write_script(program, options);
  }
};

void register_ur(ukms::PluginRegistrar& r) { r.add_exporter(std::make_unique<UrScriptExporter>()); }

}  // namespace

UKMS_PLUGIN("ukms.exporter.urscript", "1.0.0", "Universal Robots URScript programs", register_ur)
