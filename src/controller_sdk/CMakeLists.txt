# wiper_controller_sdk: the headers a controller plugin is written against,
# nothing to link. <wiper/controller_abi.h> is the C ABI (versions 1 and 2),
# <wiper/controller.hpp> the C++ adapter that exports a class as an ABI-2
# plugin. Out of the tree: find_package(wiper) and wiper::controller_sdk.
add_library(wiper_controller_sdk INTERFACE)
add_library(wiper::controller_sdk ALIAS wiper_controller_sdk)
target_include_directories(wiper_controller_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_compile_features(wiper_controller_sdk INTERFACE cxx_std_17)
install(TARGETS wiper_controller_sdk EXPORT wiperTargets)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/wiper DESTINATION include)
