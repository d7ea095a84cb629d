# Separate projects' view of an installed Tessera, as a user has it: one program that links
# the kernel alone (no OpenMP, no libpng: scripts/test checks with ldd), one that links all.
cmake_minimum_required(VERSION 3.25)
project(TesseraConsumer LANGUAGES CXX)
find_package(Tessera 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE Tessera::kernel)
add_executable(consumer_all all.cpp)
target_link_libraries(consumer_all PRIVATE Tessera::io)
