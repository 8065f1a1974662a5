# Strict reading of a user's YAML, every error with file and line: the experiment loaders and
# diagnose's nominal model read their files through it.
sistr_add_library(config SOURCES
    src/yaml_fields.cpp)
target_link_libraries(sistr_config PUBLIC sistr::core yaml-cpp)
