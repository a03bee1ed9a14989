# core/production: the production database of the cell (runs, parts, alarms, state changes in SQLite
# through Qt SQL's QSQLITE driver, Debian package libqt6sql6-sqlite), CSV export, and the production
# statistics that the headless run also computes from memory. Qt Core and Sql only.
find_package(Qt6 REQUIRED COMPONENTS Sql)

deltapick_add_core_library(production
  SOURCES
    production_types.h production_types.cpp
    statistics.h statistics.cpp
    production_csv.h production_csv.cpp
    production_schema.h production_schema.cpp
    production_db.h production_db.cpp production_db_queries.cpp
  LINKS
    deltapick::files Qt6::Core Qt6::Sql)
