# One paper scene, run with edem into results/<scene>/; time and memory recorded.
rule run_scene:
    input:
        solver=SOLVER,
        scene=lambda w: scene_file(w.scene),
    output:
        [f"{RESULTS}/{{scene}}/{name}" for name in RUN_FILES],
    params:
        out=lambda w: f"{RESULTS}/{w.scene}",
        sets=lambda w: overrides(w.scene),
    log:
        f"{RESULTS}/logs/run_scene/{{scene}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/run_scene/{{scene}}.tsv"
    # What a cluster job asks for (profiles/slurm); ignored by a local -c2 run.
    threads: 1
    resources:
        mem_mb=2000,
        runtime=60,
    wildcard_constraints:
        scene="[A-Za-z0-9_]+",
    shell:
        "{input.solver} run {input.scene} --out {params.out} {params.sets} > {log} 2>&1"


# Every scene's size, cost, energy balance and fracture metrics in one table.
rule scene_table:
    input:
        [f"{RESULTS}/{scene}/summary.json" for scene in SCENES],
    output:
        f"{RESULTS}/scenes.csv",
    params:
        scenes=SCENES,
    log:
        f"{RESULTS}/logs/scene_table.log",
    script:
        "../scripts/scene_table.py"
