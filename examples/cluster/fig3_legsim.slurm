#!/bin/bash
# Fig. 3a on the ODE leg (scripts/fig3_legsim.lua) on a Slurm cluster: one MPI rank per node,
# each with the node's cores as worker threads. Rank 0 hands out the cells (and the tasks of
# each cell's basin search) as ranks ask for them, gathers the results and writes the CSVs and
# the plot; the result is byte-identical to a one-process run. The checkpoint makes the job resumable: resubmitted after a time limit or a
# node failure (--requeue), it computes only the cells not yet in the journal.
#
#   sbatch examples/cluster/fig3_legsim.slurm          (from the hoplab checkout)
#
# The grid took 2730 s of CPU on a 2.1 GHz AMD EPYC VM before the physical leg (docs/PAPER.md, "Fig. 3a
# on the ODE leg"); the continuous map costs up to twice that (a lead-in hop per fresh apex), so
# 4 nodes of 32 cores finish it in minutes; the time limit leaves room for slower nodes.
#
#SBATCH --job-name=hoplab-fig3-legsim
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=04:00:00
#SBATCH --requeue
#SBATCH --output=fig3_legsim-%j.log
set -euo pipefail

hoplab=${HOPLAB:-build/src/cli/hoplab}

# Debian's Open MPI starts under srun through PMIx; `mpirun` inside the allocation works too.
srun --mpi=pmix "$hoplab" run scripts/fig3_legsim.lua --out out/fig3_legsim \
  --set alphas=9,11,13,15 --set n_k=71 --set n_y=40 --set checkpoint=fig3_legsim.ckpt
