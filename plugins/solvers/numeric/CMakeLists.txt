# The generic numeric IK solver (issue 4): damped least squares for any serial chain.
ukms_add_plugin(ukms-solver-numeric
  SOURCES plugin.cpp numeric_solver.cpp ik_problem.cpp local_search.cpp solution_set.cpp)
