# Snakemake 7 profile for a SLURM cluster: each job is one sbatch submission asking for
# the threads, memory (MB) and run time (minutes) its rule declares, so a study or sweep
# written for `snakemake -c2` runs unchanged with
#   snakemake --profile profiles/slurm
# Edit the partition/account lines for your site. Rules without their own resources get
# default-resources. Logs of the batch jobs go to results/logs/slurm/.
cluster: >-
  mkdir -p results/logs/slurm &&
  sbatch
  --parsable
  --job-name=edem.{rule}
  --cpus-per-task={threads}
  --mem={resources.mem_mb}
  --time={resources.runtime}
  --output=results/logs/slurm/{rule}.%j.out
# --partition=<partition> --account=<account>
cluster-cancel: scancel
jobs: 64
default-resources:
  - mem_mb=1000
  - runtime=30
latency-wait: 60
max-jobs-per-second: 5
rerun-incomplete: true
printshellcmds: true
keep-going: true
