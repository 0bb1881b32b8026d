# Libraries, one per layer; every layer sees the project root as include root.
add_subdirectory(scene)
add_subdirectory(model)
add_subdirectory(io)
add_subdirectory(util)
add_subdirectory(vk)
add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(viewer)
