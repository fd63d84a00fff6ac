// The good fixture's objects used from the host: dynamic_cast to the core
// interfaces across the RTLD_LOCAL boundary, NVI wrappers containing plugin
// exceptions, and the lifetime rule (objects die before their library).
#include <doctest/doctest.h>

#include <cstdlib>

#include "fixture_support.hpp"
#include "ukms/kinematics/forward.hpp"
#include "ukms/plugin/registry.hpp"
#include "ukms/scene/robot.hpp"
#include "ukms/scene/scene.hpp"

using namespace ukms;
using namespace ukms::test;

TEST_CASE("the good fixture loads and lists what it provides") {
  Registry registry;
  const PluginRecord& r = registry.load(fixture("good_objects"));
  REQUIRE(r.state == PluginState::loaded);
  CHECK(r.id == "fixture.good");
  CHECK(r.version == "1.2.3");
  CHECK(r.description == "Test fixture: one of each plugin kind");
  CHECK(r.object_types == std::vector<std::string>{"fixture.widget", "fixture.arm1"});
  CHECK(r.solvers == std::vector<std::string>{"fixture.planar1"});
  CHECK(r.exporters == std::vector<std::string>{"fixture.csv"});
  REQUIRE(registry.object_type("fixture.arm1") != nullptr);
  CHECK(registry.object_type("fixture.arm1")->info.category == "Fixtures");
  CHECK(registry.object_type("fixture.arm1")->plugin_id == "fixture.good");
}

TEST_CASE("objects made by a plugin work through the core interfaces") {
  Registry registry;
  REQUIRE(registry.load(fixture("good_objects")).state == PluginState::loaded);
  {
    auto widget = registry.create_object("fixture.widget");
    REQUIRE(widget);
    Object3D& w = **widget;
    CHECK(w.type_id() == "fixture.widget");
    CHECK(as_robot(w) == nullptr);
    // Declared properties, validated by the core before the plugin sees them.
    REQUIRE(w.property("size"));
    CHECK(w.property("size")->unit == "mm");
    CHECK(w.set("size", 250.0));
    CHECK(std::get<double>(*w.get("size")) == 250.0);
    const Status too_small = w.set("size", 0.5);
    CHECK(!too_small);
    CHECK(too_small.message().find("'size'") != std::string::npos);
    CHECK(std::get<double>(*w.get("size")) == 250.0);  // unchanged
    const Mesh m = w.tessellate();
    CHECK(m.triangle_count() == 12);
    // A throwing tessellation is contained: an empty mesh, no exception.
    REQUIRE(w.set("throw_on_tessellate", true));
    CHECK(w.tessellate().empty());
  }
  {
    auto arm = registry.create_object("fixture.arm1");
    REQUIRE(arm);
    Robot* robot = as_robot(**arm);  // dynamic_cast across the library boundary
    REQUIRE(robot != nullptr);
    CHECK(dynamic_cast<Object3D*>(robot) == arm->get());
    CHECK(robot->dof() == 1);
    CHECK(robot->set_joints(JointVector::Constant(1, kPi / 2)));
    const Pose T = forward_kinematics(robot->chain(), robot->joints());
    CHECK(T.translation().isApprox(Vector3(0, 300, 0), 1e-12));
    CHECK(!robot->tessellate_link(1).empty());
  }
}

TEST_CASE("a plugin's solver solves, and its exceptions come back as a status") {
  Registry registry;
  REQUIRE(registry.load(fixture("good_objects")).state == PluginState::loaded);
  auto arm = registry.create_object("fixture.arm1");
  REQUIRE(arm);
  const Chain& chain = as_robot(**arm)->chain();
  const auto candidates = registry.solvers_for(chain);
  REQUIRE(candidates.size() == 1);
  const IkSolver& solver = *candidates.front();
  CHECK(solver.id() == "fixture.planar1");

  const IkResult ok = solver.solve(chain, make_pose(Vector3(0, -300, 0), rot_z(-kPi / 2)));
  REQUIRE(ok.status == IkStatus::ok);
  REQUIRE(ok.solutions.size() == 1);
  CHECK(ok.solutions[0].joints[0] == doctest::Approx(-kPi / 2));
  CHECK(ok.solutions[0].position_error_mm < 1e-9);

  const IkResult thrown = solver.solve(chain, make_pose(Vector3(300, 0, 1234)));
  CHECK(thrown.status == IkStatus::no_convergence);
  CHECK(thrown.message == "solver 'fixture.planar1' failed: fixture.planar1: asked to throw");

  ChainSpec two;
  two.rows = chain.spec().rows;
  two.rows.push_back(two.rows.front());
  const IkResult refused = solver.solve(*Chain::create(two), Pose::Identity());
  CHECK(refused.status == IkStatus::unsupported);
  CHECK(refused.message.find("serves one revolute joint") != std::string::npos);
}

TEST_CASE("a plugin's exporter writes through the core wrapper") {
  Registry registry;
  REQUIRE(registry.load(fixture("good_objects")).state == PluginState::loaded);
  const Exporter* e = registry.exporter("fixture.csv");
  REQUIRE(e != nullptr);
  CHECK(e->extensions() == std::vector<std::string>{".csv"});
  ChainSpec spec;
  spec.rows = {{JointType::revolute, 0.0, 0.0, 300.0, 0.0, -kPi, kPi}};
  spec.joint_map = {{-1.0, deg_to_rad(10)}};
  Program program{.name = "demo", .robot_name = "arm", .chain = *Chain::create(spec)};
  ProgramMove move;
  move.target_name = "p1";
  move.joints = JointVector::Constant(1, deg_to_rad(30));
  move.speed = 50;
  program.moves.push_back(move);
  auto files = e->write(program, {});
  REQUIRE(files);
  REQUIRE(files->size() == 1);
  CHECK((*files)[0].name == "demo.csv");
  CHECK((*files)[0].content == "p1,-20\n");
  program.moves[0].speed = 0;  // checked by the core before the plugin runs
  CHECK(!e->write(program, {}));
}

TEST_CASE("a plugin object lives in a scene like a core object") {
  Registry registry;
  REQUIRE(registry.load(fixture("good_objects")).state == PluginState::loaded);
  Scene scene;
  auto arm = scene.add(*registry.create_object("fixture.arm1"), "arm");
  REQUIRE(arm);
  auto widget = scene.add(*registry.create_object("fixture.widget"), "tool box", *arm, 1);
  REQUIRE(widget);
  as_robot(scene.object(*arm))->set_joints(JointVector::Constant(1, kPi));
  CHECK(scene.world_T_node(*widget).translation().isApprox(Vector3(-300, 0, 0), 1e-12));
}

TEST_CASE("registry destruction: plugin-made objects die first, then the libraries close") {
  ScratchDir dir("lifetime");
  const fs::path copy = dir.add("good_objects", "p", "lifetime_good");
  ::unsetenv("UKMS_FIXTURE_DESTROYED");
  {
    Registry registry;
    REQUIRE(registry.load(copy).state == PluginState::loaded);
    CHECK(is_mapped(copy));
    {
      // The document (here one object) goes before the registry.
      auto widget = registry.create_object("fixture.widget");
      REQUIRE(widget);
    }
    CHECK(std::string(std::getenv("UKMS_FIXTURE_DESTROYED")) == "widget");
  }
  // The solver and exporter destructors ran (in mapped code: no crash), then dlclose.
  CHECK(std::string(std::getenv("UKMS_FIXTURE_DESTROYED")) == "widget,exporter,solver");
  CHECK(!is_mapped(copy));
}
