# The workflow's default profile: Snakemake reads it by itself for every run started from the
# project's root (profiles/default next to the Snakefile), so the plain `snakemake --cores 2`
# of the README needs no flags.  `--workflow-profile none` ignores it.
#
# After a run was killed (SIGKILL, a lost terminal, a crashed machine) the outputs of the jobs
# that were running are marked incomplete; rerun-incomplete makes the next plain run rebuild
# exactly those (Snakemake lists them as the reason of each such job) instead of stopping with
# "IncompleteFilesException".  A run stopped with Ctrl-C (SIGINT) or SIGTERM cleans up by itself.
rerun-incomplete: true
