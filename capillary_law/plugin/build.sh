#!/bin/sh
# Build the constant-capillary Law2 plugin (ConstantCapillary.cpp) for Debian 12's YADE 2023.02a
# (package yade 2023.02a-1, double precision) and lay out a YADE_PREFIX under which `import yade`
# loads it beside Debian's own plugins.
#
#   YADE_SRC=/path/to/yade-2023.02a-source [BUILD_DIR=/tmp/yade-constcap] sh capillary_law/plugin/build.sh
#   export YADE_PREFIX=$BUILD_DIR/prefix      # then yade, yade-batch or /usr/bin/python3 as usual
#
# YADE_SRC: a YADE source tree at tag 2023.02a, a release tarball or a git checkout (only its headers
# are used: core/, lib/, pkg/).
# Build dependencies (Debian 12): g++ libboost1.74-dev libboost-log1.74-dev libboost-python1.74-dev
#   libeigen3-dev python3-dev libcgal-dev libgmp-dev libmpfr-dev libopenmpi-dev
set -eu
: "${YADE_SRC:?set YADE_SRC to a YADE 2023.02a source tree}"
BUILD_DIR=${BUILD_DIR:-/tmp/yade-constcap}
YADE_LIB=/usr/lib/x86_64-linux-gnu/yade-double
HERE=$(cd "$(dirname "$0")" && pwd)

# A release tarball names its version in RELEASE; a git checkout of the tag has none, and its
# ChangeLog opens with the heading "yade-2023.02a".
release=$(cat "$YADE_SRC/RELEASE" 2>/dev/null || sed -n 's/^yade-//p' "$YADE_SRC/ChangeLog" 2>/dev/null | head -n 1)
[ "$release" = "2023.02a" ] || { echo "build.sh: $YADE_SRC (RELEASE or ChangeLog) says '$release', need 2023.02a" >&2; exit 2; }
installed=$(dpkg-query -W -f='${Version}' yade 2>/dev/null || true)
[ "$installed" = "2023.02a-1" ] || { echo "build.sh: Debian yade is '$installed', need 2023.02a-1" >&2; exit 2; }

# The -D flags below are what YADE 2023.02a's CMakeLists.txt defines for Debian's feature list;
# refuse to build if the installed YADE reports other features (the class layouts would differ).
EXPECTED="LOGGER USEFUL_ERRORS COMPLEX_MP VTK OPENMP GTS QT5 CGAL PFVFLOW PFVFLOW LINSOLV MPI TWOPHASEFLOW LS_DEM FEMLIKE GL2PS LBMFLOW THERMAL PARTIALSAT POTENTIAL_PARTICLES"
features=$(/usr/bin/python3 -c "import sys; sys.path.append('$YADE_LIB/py'); import yade.config as c; print(' '.join(c.features))" | tail -n 1)
[ "$features" = "$EXPECTED" ] || { echo "build.sh: yade.config.features = '$features', expected '$EXPECTED'" >&2; exit 2; }

DEFS="-DYADE_BOOST_LOG -DBOOST_LOG_DYN_LINK -DMAX_LOG_LEVEL=5 -DYADE_REAL_BIT=64 -DYADE_REAL_DEC=15
 -DYADE_COMPLEX_MP -DEIGEN_DONT_VECTORIZE -DEIGEN_DONT_ALIGN -DEIGEN_DISABLE_UNALIGNED_ARRAY_ASSERT
 -DYADE_ODEINT -DYADE_VTK -DYADE_OPENMP -DYADE_GTS -DYADE_OPENGL -DYADE_QT5 -DQT_NO_KEYWORDS
 -DYADE_CGAL -DCGAL_DISABLE_ROUNDING_MATH_CHECK -DFLOW_ENGINE -DLINSOLV -DYADE_MPI -DTWOPHASEFLOW
 -DYADE_LS_DEM -DYADE_FEM -DYADE_GL2PS -DLBM_ENGINE -DTHERMAL -DPARTIALSAT -DYADE_POTENTIAL_PARTICLES"
INCS="-I$YADE_SRC -I/usr/include/eigen3 -I/usr/include/python3.11 -I/usr/lib/x86_64-linux-gnu/openmpi/include"

mkdir -p "$BUILD_DIR"
# One file, one job, niced: it takes a few minutes (YADE's headers are heavy).
nice -n 5 g++ -std=c++17 -O2 -fPIC -fopenmp -frounding-math $DEFS $INCS \
    -c "$HERE/ConstantCapillary.cpp" -o "$BUILD_DIR/ConstantCapillary.o"
nice -n 5 g++ -shared -fopenmp -o "$BUILD_DIR/libConstantCapillary.so" "$BUILD_DIR/ConstantCapillary.o" \
    -L"$YADE_LIB" -Wl,-rpath,"$YADE_LIB" -lpkg_dem -lpkg_common -lyade

# yade/config.py takes its plugin directory from $YADE_PREFIX/lib/x86_64-linux-gnu/yade-double and
# yade/__init__.py loads every lib*.so found under it: Debian's plugins (symbolic links), its py/
# (a link, not walked) and ours.
P="$BUILD_DIR/prefix/lib/x86_64-linux-gnu/yade-double"
mkdir -p "$P/plugin"
for f in "$YADE_LIB"/lib*.so; do ln -sf "$f" "$P/"; done
ln -sfn "$YADE_LIB/py" "$P/py"
ln -sf "$BUILD_DIR/libConstantCapillary.so" "$P/plugin/libConstantCapillary.so"
echo "built $BUILD_DIR/libConstantCapillary.so; use it with: export YADE_PREFIX=$BUILD_DIR/prefix"
