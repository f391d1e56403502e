import glob

# The solver, built with CMake (Release) from the sources.
rule build_solver:
    input:
        "CMakeLists.txt",
        "CMakePresets.json",
        "solver/CMakeLists.txt",
        sorted(glob.glob("solver/include/edem/*.hpp") + glob.glob("solver/src/*.cpp")),
        "solver/app/main.cpp",
    output:
        SOLVER,
    log:
        f"{RESULTS}/logs/build_solver.log",
    threads: 2
    shell:
        "(cmake --preset release && cmake --build --preset release --target edem -j {threads}) > {log} 2>&1"
