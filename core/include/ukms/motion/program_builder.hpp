#pragma once
// From a solved path to what exporters write (ukms/export/program.hpp).

#include "ukms/export/program.hpp"
#include "ukms/motion/path_problem.hpp"
#include "ukms/motion/path_solution.hpp"

namespace ukms {

/// The program of a solved path: name, robot, chain (joint map and tool), tool and
/// user frame numbers of the first move, and per move its type, target pose in the
/// base frame, chosen joints (DH values) and configuration, via point, speed, zone and
/// comment. Fails, listing the error findings, unless `solution.complete()`.
Expected<Program> make_program(const PathProblem& problem, const PathSolution& solution);

}  // namespace ukms
