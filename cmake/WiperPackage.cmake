# `cpack -G DEB` in the build directory: the Debian package wiper_<version>_<arch>.deb
# of everything cmake/WiperInstall.cmake installs, under /usr. The shared
# libraries the program links (Bullet, assimp, OSMesa, libpng, libstdc++...)
# become Depends through dpkg-shlibdeps (package dpkg-dev); the programs it
# starts are listed here. tests/install/package_test checks it (label long).
set(WIPER_PACKAGE_MAINTAINER "wiper developers <wiper@example.org>"
    CACHE STRING "The Maintainer field of the Debian package (Name <address>)")

# cpack (and `make install`) would otherwise build `all` first, the tests and
# benchmarks included: they package what is built (`cmake --build build
# --target installable`, cmake/WiperInstall.cmake; scripts/setup.sh does).
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

set(CPACK_PACKAGE_NAME wiper)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY ${PROJECT_DESCRIPTION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${WIPER_PACKAGE_MAINTAINER})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The extended description under the summary line (CPack indents it).
set(CPACK_PACKAGE_DESCRIPTION
    "The wiper program runs scenario files on three plants of increasing
fidelity (the thesis's maps, the exact planar model, a Bullet machine),
with blind controllers that see only impact times, and writes impacts,
plots, reports and rendered videos. Built-in and plugin controllers;
the package also holds the headers, static libraries and CMake package
(find_package(wiper)) to build controller plugins and to link the
analytic models.")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Started by the program, not linked: gnuplot draws a run's plots, ffmpeg
# encodes its video, python3 runs Python controllers; the Python module
# `wiper` takes and returns numpy arrays.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "gnuplot-nox | gnuplot, ffmpeg, python3, python3-numpy")
# To build a plugin or link wiper::analytic against the installed package.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "cmake, g++, libeigen3-dev")
include(CPack)
