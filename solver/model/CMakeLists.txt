# The model: scene data and parameter tables, the laws (contact and bond), what a scene
# sets up (state, pore-springs) and the critical step. No YAML and no threads.
edem_library(edem_model setup.cpp critical_step.cpp)
target_link_libraries(edem_model PUBLIC edem_core)
