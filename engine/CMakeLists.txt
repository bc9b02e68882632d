# One library per engine folder; the link lines below are the layer rules of README.md:
# nothing that knows volumes includes Vulkan, and nothing but gpu/ creates Vulkan objects.
add_subdirectory(core)
add_subdirectory(volume)
add_subdirectory(io)
add_subdirectory(gpu)
add_subdirectory(scene)
add_subdirectory(anim)
add_subdirectory(plan)
add_subdirectory(reference)
add_subdirectory(render)
