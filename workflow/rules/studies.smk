# The speed/accuracy trade: reference problems with exact answers at time steps from
# 1/100 of the critical step to the critical step; error against dt and wall time.
rule accuracy_study:
    input:
        tool=ACCURACY_TOOL,
        scene=scene_file("fig3_case2"),
    output:
        f"{RESULTS}/studies/accuracy.csv",
    log:
        f"{RESULTS}/logs/accuracy_study.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=30,
    shell:
        "{input.tool} {output} configs/scenes > {log} 2>&1"


rule accuracy_figure:
    input:
        f"{RESULTS}/studies/accuracy.csv",
    output:
        figures=[
            report(
                f"{FIGURES}/speed_accuracy.png",
                caption="../report/accuracy_figure.rst",
                category="Speed and accuracy",
            ),
            f"{FIGURES}/speed_accuracy.pdf",
        ],
        table=f"{RESULTS}/studies/largest_dt.csv",
    params:
        scripts=SCRIPTS,
        tolerance=0.01,
    log:
        f"{RESULTS}/logs/accuracy_figure.log",
    script:
        "../scripts/accuracy_figure.py"


# Throughput: element-steps per second of a settling lattice against N, with and without
# pore-springs, and the bytes each element holds (Google Benchmark, one job on its own).
rule throughput:
    input:
        BENCH_TOOL,
    output:
        f"{RESULTS}/studies/throughput.json",
    params:
        sizes="|".join(str(10**k) for k in range(3, 8) if 10**k <= config.get("throughput_max_elements", 10**6)),
    log:
        f"{RESULTS}/logs/throughput.log",
    threads: 2
    resources:
        mem_mb=4000,
        runtime=60,
    shell:
        "{input} --benchmark_filter='/({params.sizes})/' --benchmark_out={output}"
        " --benchmark_out_format=json > {log} 2>&1"


rule throughput_figure:
    input:
        f"{RESULTS}/studies/throughput.json",
    output:
        figures=[
            report(
                f"{FIGURES}/throughput.png",
                caption="../report/throughput_figure.rst",
                category="Speed and accuracy",
            ),
            f"{FIGURES}/throughput.pdf",
        ],
        table=f"{RESULTS}/studies/throughput.csv",
    params:
        scripts=SCRIPTS,
    log:
        f"{RESULTS}/logs/throughput_figure.log",
    script:
        "../scripts/throughput_figure.py"


# Optional: edem beside LAMMPS on the identical lattice (skipped where lmp is absent).
rule lammps_compare:
    input:
        bench=BENCH_TOOL,
        deck="configs/lammps/settling.in",
    output:
        f"{RESULTS}/studies/lammps.csv",
    params:
        sizes=[n for n in (10000, 100000) if n <= config.get("throughput_max_elements", 10**6)] or [1000],
        rounds=7,
    log:
        f"{RESULTS}/logs/lammps_compare.log",
    threads: 2
    resources:
        mem_mb=2000,
        runtime=30,
    script:
        "../scripts/lammps_compare.py"


# YADE beside edem on the same bonded lattice, one thread each (skipped without yade).
rule yade_compare:
    input:
        bench=BENCH_TOOL,
        script="configs/yade/bonded_lattice.py",
    output:
        f"{RESULTS}/studies/yade.csv",
    params:
        sizes=[10000] if config.get("throughput_max_elements", 10**6) >= 10000 else [1000],
        rounds=5,
    log:
        f"{RESULTS}/logs/yade_compare.log",
    threads: 2
    resources:
        mem_mb=2000,
        runtime=30,
    script:
        "../scripts/yade_compare.py"
