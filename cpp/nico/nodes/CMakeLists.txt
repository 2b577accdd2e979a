# LCM nodes: the simulated robot (nico-sim's core), the reaching controller (nico-reach's core), and the
# lock-step driver that puts the simulated robot behind a bus inside one process. The reach node is a
# library of its own, so that nico-reach stays free of MuJoCo.
add_library(nico_sim_nodes STATIC sim_node.cpp stereo_publisher.cpp lockstep_driver.cpp)
add_library(nico::sim_nodes ALIAS nico_sim_nodes)
target_include_directories(nico_sim_nodes PUBLIC ${PROJECT_SOURCE_DIR}/cpp)
target_link_libraries(nico_sim_nodes PUBLIC nico::sim nico::runtime)

add_library(nico_reach_node STATIC reach_node.cpp)
add_library(nico::reach_node ALIAS nico_reach_node)
target_include_directories(nico_reach_node PUBLIC ${PROJECT_SOURCE_DIR}/cpp)
target_link_libraries(nico_reach_node PUBLIC nico::control nico::vision nico::runtime)
