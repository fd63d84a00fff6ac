// The kuka-krl exporter plugin.
#include <memory>

#include "kuka_krl_writer.hpp"
#include "ukms/plugin/abi.hpp"
#include "ukms/plugin/registrar.hpp"

namespace {

class KukaKrlExporter final : public ukms::Exporter {
  std::string_view do_id() const override { return "kuka-krl"; }
  std::string_view do_label() const override { return "KUKA KRL (.src + .dat)"; }
  std::vector<std::string> do_extensions() const override { return {".src", ".dat"}; }
  ukms::Expected<std::vector<ukms::ExportedFile>> do_write(
      const ukms::Program& program, const ukms::ExportOptions& options) const override {
    return ukms::kuka::write_krl(program, options);
  }
};

void register_kuka(ukms::PluginRegistrar& r) { r.add_exporter(std::make_unique<KukaKrlExporter>()); }

}  // namespace

UKMS_PLUGIN("ukms.exporter.kuka-krl", "1.0.0", "KUKA KRL .src and .dat programs", register_kuka)
