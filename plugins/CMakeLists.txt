# No plugin reads errno: without this GCC calls libm for every square root.
add_compile_options(-fno-math-errno)

add_subdirectory(verlet)
add_subdirectory(stick)
add_subdirectory(pin)
add_subdirectory(box_world)
add_subdirectory(plane)
add_subdirectory(xpbd)
add_subdirectory(orthogonal)
add_subdirectory(limits)
add_subdirectory(ccd_world)
