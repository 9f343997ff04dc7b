tether_add_plugin(stick KINDS stick SOURCES stick.cpp)
# With FMA contraction GCC may fuse |δ|² differently in init() and project(),
# so a stick at its derived rest length would still move by an ulp on its
# first pass. The kernel is bound by memory dependencies, not arithmetic:
# measured no slower without it.
target_compile_options(stick PRIVATE -ffp-contract=off)
