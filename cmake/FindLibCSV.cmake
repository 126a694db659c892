# FindLibCSV.cmake: libcsv (Debian libcsv-dev ships neither a CMake config nor a .pc file).
# Gives the imported target LibCSV::csv. Used by logs/ and installed beside wallpushConfig.cmake,
# whose logs component re-finds it.
include(${CMAKE_CURRENT_LIST_DIR}/wallpushFindLibrary.cmake)
wallpush_find_simple_library(LibCSV csv.h csv LibCSV::csv)
