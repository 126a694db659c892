# FindLZ4.cmake: liblz4 (Debian liblz4-dev ships a .pc file but no CMake config). Gives the
# imported target LZ4::LZ4 (the LZ4 frame API, lz4frame.h). Used by logs/ (MCAP chunks) and
# installed beside wallpushConfig.cmake, whose logs component re-finds it.
include(${CMAKE_CURRENT_LIST_DIR}/wallpushFindLibrary.cmake)
wallpush_find_simple_library(LZ4 lz4frame.h lz4 LZ4::LZ4)
