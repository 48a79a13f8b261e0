# The highD recording format (read, validate, write) and its lane conventions, shared by the
# highd replay env and the highway env's export-highd command.
list(APPEND MTHRL_HIGHD_SOURCES src/highd/csv_cursor.cpp src/highd/reader.cpp
     src/highd/writer.cpp src/highd/geometry.cpp src/highd/derive.cpp)
