# Reading inputs back: numeric CSV columns and bounded files.
mthrl_add_test(io_test SOURCES csv_columns_test.cpp)
