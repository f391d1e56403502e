import glob


# The solver and the study tools, built with CMake (Release) from the sources, in one
# job so that two builds never share the build tree at once. Its output is a stamp (the
# built solver's --version line), never a binary: Snakemake deletes a job's outputs before
# it runs it, and with build/ linked to another checkout's build that deleted the other
# checkout's binaries before cmake failed. The runs take the stamp as their input and run
# the binary by its path. With --config solver=PATH the runs use that binary (their input)
# and this rule still builds the study tools.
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
        BUILD_STAMP,
    log:
        f"{RESULTS}/logs/build_solver.log",
    threads: 2
    resources:
        mem_mb=4000,
        runtime=30,
    shell:
        "(cmake --preset release && cmake --build --preset release --target edem edem_accuracy edem_bench"
        " -j {threads}) > {log} 2>&1"
        " && {BUILT_SOLVER} --version > {output}.partial && mv {output}.partial {output}"
