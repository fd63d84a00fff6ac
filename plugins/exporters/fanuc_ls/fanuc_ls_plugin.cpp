// The fanuc-ls exporter plugin.
#include <memory>

#include "fanuc_ls_writer.hpp"
#include "ukms/plugin/abi.hpp"
#include "ukms/plugin/registrar.hpp"

namespace {

class FanucLsExporter final : public ukms::Exporter {
  std::string_view do_id() const override { return "fanuc-ls"; }
  std::string_view do_label() const override { return "FANUC TP ASCII (.LS)"; }
  std::vector<std::string> do_extensions() const override { return {".LS"}; }
  ukms::Expected<std::vector<ukms::ExportedFile>> do_write(
      const ukms::Program& program, const ukms::ExportOptions& options) const override {
    return ukms::fanuc::write_ls(program, options);
  }
};

void register_fanuc(ukms::PluginRegistrar& r) { r.add_exporter(std::make_unique<FanucLsExporter>()); }

}  // namespace

UKMS_PLUGIN("ukms.exporter.fanuc-ls", "1.0.0", "FANUC TP ASCII .LS programs", register_fanuc)
