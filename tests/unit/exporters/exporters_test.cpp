// The four teach-pendant exporters against the lint, golden files and round trips.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "case_study_programs.hpp"
#include "export_harness.hpp"
#include "ukms/export/move_form.hpp"
#include "ukms/io/atomic_file.hpp"
#include "ukms/math/convention.hpp"

namespace ukms::test {
namespace {

std::vector<std::pair<std::string, Program>> case_studies() {
  return {{"case_study_1", case_study_1_program()}, {"case_study_2", case_study_2_program()}};
}

// Poses and joints read back equal the program within the printed precision.
void check_round_trip(const std::string& id, const Program& program, const lint::LintResult& parsed,
                      bool cartesian) {
  REQUIRE(parsed.moves.size() == program.moves.size());
  const Chain chain = program_chain(program);
  const Pose user_T_base = program.base_T_user_frame.inverse();
  for (std::size_t i = 0; i < program.moves.size(); ++i) {
    const ProgramMove& m = program.moves[i];
    const lint::LintMove& lm = parsed.moves[i];
    CAPTURE(id);
    CAPTURE(i);
    CHECK(lm.type == m.type);
    const lint::LintPoint& p = parsed.points.at(lm.target);
    if (p.joint_form) {
      CHECK(writes_joint_form(chain, m, cartesian));  // wrist-singular targets stay joints
      JointVector c = chain.to_controller(m.joints);
      // Printed with 3 (FANUC), 4 (ABB, KUKA) or 6 (UR, rad) decimals.
      CHECK((p.joints - c).cwiseAbs().maxCoeff() < deg_to_rad(0.0006));
    } else {
      const PoseDistance d = pose_distance(p.pose, user_T_base * m.base_T_target);
      CHECK(d.position_mm < 0.0006 * (id == "urscript" ? 2.0 : 1.0));
      CHECK(d.orientation_rad < deg_to_rad(0.0006) * 2);
    }
  }
}

std::string golden_dir(const std::string& id, const std::string& study, bool cartesian) {
  return std::string(UKMS_SOURCE_DIR) + "/tests/golden/" + id + "/" + study + (cartesian ? "_cartesian" : "");
}

}  // namespace

TEST_CASE("exporters: both case studies in every format pass the lint and read back equal") {
  for (const auto& [study, program] : case_studies())
    for (const std::string& id : exporter_ids())
      for (bool cartesian : {false, true}) {
        ExportOptions o = fixed_time();
        o.cartesian = cartesian;
        lint::LintResult parsed;
        export_linted(id, program, o, &parsed);
        check_round_trip(id, program, parsed, cartesian);
      }
}

TEST_CASE("exporters: golden files, byte for byte (set UKMS_UPDATE_GOLDEN=1 to rewrite them)") {
  const bool update = std::getenv("UKMS_UPDATE_GOLDEN") != nullptr;
  for (const auto& [study, program] : case_studies())
    for (const std::string& id : exporter_ids())
      for (bool cartesian : {false, true}) {
        ExportOptions o = fixed_time();
        o.cartesian = cartesian;
        const auto files = export_linted(id, program, o);
        const std::string dir = golden_dir(id, study, cartesian);
        for (const ExportedFile& f : files) {
          const std::string path = dir + "/" + f.name;
          CAPTURE(path);
          if (update) {
            std::filesystem::create_directories(dir);
            REQUIRE(write_file_atomically(path, f.content));
            continue;
          }
          auto golden = read_file(path);
          REQUIRE_MESSAGE(golden.has_value(), "missing golden file " << path);
          CHECK(*golden == f.content);
        }
      }
}

TEST_CASE("exporters: the date is the only thing that changes between two exports") {
  const Program p = case_study_2_program();
  for (const std::string& id : exporter_ids()) {
    ExportOptions a = fixed_time(), b;
    b.timestamp = "2031-07-15 08:09:10";
    auto fa = exporter_registry().exporter(id)->write(p, a);
    auto fb = exporter_registry().exporter(id)->write(p, b);
    REQUIRE(fa);
    REQUIRE(fb);
    REQUIRE(fa->size() == fb->size());
    for (std::size_t i = 0; i < fa->size(); ++i) {
      std::string x = (*fa)[i].content, y = (*fb)[i].content;
      if (id == "fanuc-ls") {
        CHECK(y.find("DATE 31-07-15  TIME 08:09:10") != std::string::npos);
        for (std::string* s : {&x, &y})
          for (std::size_t k; (k = s->find("DATE ")) != std::string::npos;) s->replace(k, 29, "");
      }
      CHECK(x == y);
    }
  }
}

}  // namespace ukms::test
