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
    shell:
        "{input.tool} {output} configs/scenes > {log} 2>&1"


rule accuracy_figure:
    input:
        f"{RESULTS}/studies/accuracy.csv",
    output:
        figures=[f"{FIGURES}/speed_accuracy.{ext}" for ext in ("png", "pdf")],
        table=f"{RESULTS}/studies/largest_dt.csv",
    params:
        scripts=SCRIPTS,
        tolerance=0.01,
    log:
        f"{RESULTS}/logs/accuracy_figure.log",
    script:
        "../scripts/accuracy_figure.py"
