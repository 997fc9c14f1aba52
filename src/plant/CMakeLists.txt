# wiper_plant: the Plant interface and its ground truth (TrueImpact,
# ImpactRecord, ObjectState, PlantSnapshot). Plants, sensors, the closed loop
# and the recorders link it; the controllers do not, and cannot include it.
add_library(wiper_plant INTERFACE)
target_link_libraries(wiper_plant INTERFACE wiper_core Eigen3::Eigen)
wiper_include_root(wiper_plant INTERFACE)
