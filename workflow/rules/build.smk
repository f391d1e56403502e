import glob


# The solver and the study tools, built with CMake (Release) from the sources, in one
# job so that two builds never share the build tree at once. With --config solver=PATH
# the runs use that binary and this rule makes only the study tools.
rule build_solver:
    input:
        "CMakeLists.txt",
        "CMakePresets.json",
        "bench/CMakeLists.txt",
        # Every library folder's sources, headers and build files (solver/*/, laws too).
        sorted(
            glob.glob("solver/**/*.[ch]pp", recursive=True)
            + glob.glob("solver/**/CMakeLists.txt", recursive=True)
            + glob.glob("solver/**/*.cmake", recursive=True)
        ),
        sorted(glob.glob("bench/*.cpp")),
    output:
        # Never a solver given from outside (--config solver=PATH; see common.smk).
        [] if EXTERNAL_SOLVER else BUILT_SOLVER,
        ACCURACY_TOOL,
        BENCH_TOOL,
    log:
        f"{RESULTS}/logs/build_solver.log",
    threads: 2
    resources:
        mem_mb=4000,
        runtime=30,
    shell:
        "(cmake --preset release && cmake --build --preset release --target edem edem_accuracy edem_bench"
        " -j {threads}) > {log} 2>&1"
