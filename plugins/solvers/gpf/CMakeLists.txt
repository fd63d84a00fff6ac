# The GPF analytic solver (thesis chapter 3): every 6R chain with the Generic
# Puma-Fanuc structure, eight solutions in the thesis' order.
ukms_add_plugin(ukms-solver-gpf SOURCES gpf_model.cpp gpf_ik.cpp gpf_solver.cpp)
