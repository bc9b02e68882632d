add_library(voltra_core STATIC log.cpp)
target_include_directories(voltra_core PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(voltra_core PUBLIC glm::glm OpenMP::OpenMP_CXX)
target_compile_definitions(voltra_core PUBLIC GLM_FORCE_EXPLICIT_CTOR)
