# What a run's state means: bodies (groups joined by intact pore-springs) and the
# fracture metrics of CDEs.
edem_library(edem_analysis bodies.cpp metrics.cpp laboratory.cpp)
target_link_libraries(edem_analysis PUBLIC edem_engine)
target_compile_options(edem_analysis PRIVATE -fno-math-errno)
