# genu_database: clinic data over Qt SQL (QSQLITE embedded, QPSQL for a clinic server): schema and
# migrations, accounts and the audit trail, repositories, the session recorder thread.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Sql)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)

# The SQL migrations and the shipped protocol templates are compiled in, so that a database can be
# created and upgraded by the binary alone, with exactly the schema it was built against.
function(genu_embed_resources variable)
  set(entries "")
  foreach(file IN LISTS ARGN)
    file(READ "${file}" text)
    if(text MATCHES "\\)genu_resource\"")
      message(FATAL_ERROR "${file} contains the raw-string delimiter )genu_resource\"")
    endif()
    get_filename_component(name "${file}" NAME)
    string(APPEND entries "    {\"${name}\", R\"genu_resource(${text})genu_resource\"},\n")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
  endforeach()
  set(${variable} "${entries}" PARENT_SCOPE)
endfunction()

file(GLOB genu_migration_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/resources/migrations/*.sql")
file(GLOB genu_protocol_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/resources/protocols/*.json")
list(SORT genu_migration_files)
list(SORT genu_protocol_files)
genu_embed_resources(GENU_MIGRATION_ENTRIES ${genu_migration_files})
genu_embed_resources(GENU_PROTOCOL_ENTRIES ${genu_protocol_files})
configure_file(embedded_resources.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_resources.cpp" @ONLY)

file(GLOB genu_database_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(genu_database STATIC ${genu_database_sources}
            "${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_resources.cpp")
target_link_libraries(genu_database
  PUBLIC genu_core Qt6::Core Qt6::Sql
  PRIVATE PkgConfig::SODIUM spdlog::spdlog Threads::Threads genu_warnings)
