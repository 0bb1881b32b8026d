# Libraries, one per layer; every layer sees the project root as include root. The `aperture`
# binary and its subcommands are in apps/, above everything here.
add_subdirectory(scene)
add_subdirectory(model)
add_subdirectory(io)
add_subdirectory(util)
add_subdirectory(vk)
add_subdirectory(render)  # the renderers' shared core
add_subdirectory(kernels)  # how kernels are built from the settings
add_subdirectory(renderers)  # one folder each, and the factory that knows them all
add_subdirectory(testing)  # test and benchmark support, never in the binary
add_subdirectory(viewer)
