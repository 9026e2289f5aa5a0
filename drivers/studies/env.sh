# Sourced by the figure scripts of drivers/studies: the repository root as working directory,
# the slipscale binary ($SLIPSCALE or the build's), MPI as root, and the Python with matplotlib
# (/usr/bin/python3 where present: a pyenv python3 may lack it).
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
bin=${SLIPSCALE:-build/drivers/slipscale}
py=$(command -v /usr/bin/python3 || command -v python3)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
