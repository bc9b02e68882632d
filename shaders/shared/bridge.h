// Lets one header declare structs and constants for both C++ and GLSL.
// C++ sees glm types in namespace voltra::shader; GLSL sees its own built-ins. glm's
// vectors are tightly packed (a vec3 is 12 bytes, 4-aligned), which is the scalar block
// layout's rule: blocks read with layout(scalar) match C++ member for member.
#ifndef VOLTRA_SHARED_BRIDGE_H
#define VOLTRA_SHARED_BRIDGE_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
#define VOLTRA_SHARED_BEGIN                                                               \
  namespace voltra::shader {                                                              \
  using vec2 = glm::vec2; using vec3 = glm::vec3; using vec4 = glm::vec4;                 \
  using ivec2 = glm::ivec2; using ivec3 = glm::ivec3; using ivec4 = glm::ivec4;           \
  using uvec4 = glm::uvec4; using uint = std::uint32_t;
#define VOLTRA_SHARED_END }
#define VOLTRA_CONST(type, name, value) inline constexpr type name = value;
#else
#define VOLTRA_SHARED_BEGIN
#define VOLTRA_SHARED_END
#define VOLTRA_CONST(type, name, value) const type name = value;
#endif

#endif
