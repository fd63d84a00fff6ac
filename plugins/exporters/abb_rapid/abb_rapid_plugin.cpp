// The abb-rapid exporter plugin.
#include <memory>

#include "abb_rapid_writer.hpp"
#include "ukms/plugin/abi.hpp"
#include "ukms/plugin/registrar.hpp"

namespace {

class AbbRapidExporter final : public ukms::Exporter {
  std::string_view do_id() const override { return "abb-rapid"; }
  std::string_view do_label() const override { return "ABB RAPID module (.mod)"; }
  std::vector<std::string> do_extensions() const override { return {".mod"}; }
  ukms::Expected<std::vector<ukms::ExportedFile>> do_write(
      const ukms::Program& program, const ukms::ExportOptions& options) const override {
    return ukms::abb::write_mod(program, options);
  }
};

void register_abb(ukms::PluginRegistrar& r) { r.add_exporter(std::make_unique<AbbRapidExporter>()); }

}  // namespace

UKMS_PLUGIN("ukms.exporter.abb-rapid", "1.0.0", "ABB RAPID .mod program modules", register_abb)
