# logs/: lab logs as instruments and labs write them (wallpush::logs): the canonical log, the
# instrument readers (Motive, ATI, ulog2csv, ULog), ROS 2 message definitions and their CDR
# decoder, the mapping YAML that turns streams into the canonical columns, frames, resampling,
# clock offsets and `log inspect`. Depends on the core; libcsv for CSV, libsqlite3 for rosbag2,
# zlib, libzstd and liblz4 for MCAP.
find_package(LibCSV REQUIRED)  # cmake/FindLibCSV.cmake
find_package(SQLite3 REQUIRED)  # CMake's FindSQLite3: rosbag2 sqlite3 storage
find_package(ZLIB REQUIRED)     # CRC-32 of MCAP chunks
find_package(zstd REQUIRED)     # MCAP zstd chunks (the package's CMake config)
find_package(LZ4 REQUIRED)      # MCAP lz4 chunks (cmake/FindLZ4.cmake)

wallpush_add_module(logs
  SOURCES wallpush/logs/csv_reader.cpp
    wallpush/logs/log.cpp
    wallpush/logs/formats/raw_table.cpp
    wallpush/logs/formats/ati.cpp
    wallpush/logs/formats/motive.cpp
    wallpush/logs/formats/ulog.cpp
    wallpush/logs/formats/ulog2csv.cpp
    wallpush/logs/mapping.cpp
    wallpush/logs/frames.cpp
    wallpush/logs/resampling.cpp
    wallpush/logs/clock_offset.cpp
    wallpush/logs/streams.cpp
    wallpush/logs/inspect.cpp
    wallpush/logs/ros/msg_definitions.cpp
    wallpush/logs/ros/cdr.cpp
    wallpush/logs/ros/sqlite_bag.cpp
    wallpush/logs/ros/mcap.cpp
  PUBLIC wallpush::core
  PRIVATE LibCSV::csv SQLite::SQLite3 ZLIB::ZLIB zstd::libzstd_shared LZ4::LZ4)
