# genu_database_tests (label database): every repository on a real temporary SQLite file and on a
# real PostgreSQL server that the tests start themselves (support/postgres_server.hpp).
file(GLOB genu_database_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp")
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Sql)

# initdb and pg_ctl of the newest PostgreSQL installed (packaging/install-deps.sh installs it).
file(GLOB genu_initdb_candidates "/usr/lib/postgresql/*/bin/initdb")
list(SORT genu_initdb_candidates COMPARE NATURAL)
list(POP_BACK genu_initdb_candidates genu_initdb)
if(genu_initdb)
  get_filename_component(genu_postgres_bin "${genu_initdb}" DIRECTORY)
else()
  set(genu_postgres_bin "/usr/lib/postgresql/15/bin")
endif()
set(GENU_POSTGRES_BIN_DIR "${genu_postgres_bin}" CACHE PATH "Where initdb and pg_ctl are, for the PostgreSQL tests")

# The recording process the crash test kills with SIGKILL.
add_executable(genu_database_recording_child child/recording_child.cpp support/test_sample_source.cpp)
target_link_libraries(genu_database_recording_child PRIVATE genu_database genu_warnings)

add_executable(genu_database_tests ${genu_database_test_sources})
target_link_libraries(genu_database_tests PRIVATE genu_database genu_test_support GTest::gtest_main genu_warnings)
target_compile_definitions(genu_database_tests PRIVATE
  GENU_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GENU_RECORDING_CHILD_PATH="$<TARGET_FILE:genu_database_recording_child>"
  GENU_CLI_PATH="$<TARGET_FILE:genu-cli>"
  GENU_POSTGRES_BIN_DIR="${GENU_POSTGRES_BIN_DIR}")
add_dependencies(genu_database_tests genu_database_recording_child genu-cli)

# One CTest entry per driver rather than one per test: the PostgreSQL server is started once per
# test process, not once per test.
add_test(NAME database.sqlite COMMAND genu_database_tests --gtest_filter=-Postgresql*)
add_test(NAME database.postgresql COMMAND genu_database_tests --gtest_filter=Postgresql*)
set_tests_properties(database.sqlite database.postgresql PROPERTIES LABELS database TIMEOUT 900)
