# A program using psxgte, either from an installed package
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/psxgte/is/installed
# or from a source tree next to it
#   cmake -S . -B build -DPSXGTE_SOURCE_DIR=/path/to/psxgte
cmake_minimum_required(VERSION 3.16)
project(psxgte_consumer LANGUAGES C)

set(PSXGTE_SOURCE_DIR "" CACHE PATH "psxgte source tree to embed (empty: find_package)")
if(PSXGTE_SOURCE_DIR)
  # Embedded: psxgte builds only its library (no tools, tests or installs).
  add_subdirectory(${PSXGTE_SOURCE_DIR} psxgte)
else()
  find_package(psxgte CONFIG REQUIRED)
endif()

add_executable(psxgte_consumer main.c)
target_link_libraries(psxgte_consumer PRIVATE psxgte::psxgte)
