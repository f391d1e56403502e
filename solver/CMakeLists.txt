# The solver's libraries, one per folder; each depends only on those below it:
#   core <- model <- scene            (the scene library: what the fuzz target links)
#   model <- engine <- analysis <- io <- app
# core: geometry, state, memory, errors, files; model: scene data, parameter tables, the
# laws and the critical step (no YAML, no threads); scene: the YAML reader, generators,
# checks and the resolved writer; engine: the step of Fig. 6 and its loops; analysis:
# fracture metrics and bodies; io: the run loop and its files; app: the command line.
function(edem_library name)
  add_library(${name} ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/solver)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

# The engine first: its loop units take the longest to compile (minutes each under the
# sanitizers), and ninja starts the jobs that are ready in the order the build file lists
# them, so they start first and the short units fill the other cores around them.
if(NOT EDEM_FUZZ)
  add_subdirectory(engine)
endif()
add_subdirectory(core)
add_subdirectory(model)
add_subdirectory(scene)
if(EDEM_FUZZ)
  return()
endif()
add_subdirectory(analysis)
add_subdirectory(io)

# Everything a program that runs scenes links: input, engine, analysis and output.
add_library(edem_lib INTERFACE)
target_link_libraries(edem_lib INTERFACE edem_scene edem_io)

add_subdirectory(app)
