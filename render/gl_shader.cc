#include "render/gl_shader.h"

#include <string>

#include "render/gl_api.h"
#include "render/render_error.h"

namespace wiper::render {

namespace {

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 mvp;
uniform mat3 normal_matrix;
out vec3 world_normal;
void main() {
  world_normal = normal_matrix * normal;
  gl_Position = mvp * vec4(position, 1.0);
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 world_normal;
uniform vec4 colour;
uniform vec3 towards_light;
out vec4 fragment;
void main() {
  vec3 n = normalize(world_normal);
  float lambert = abs(dot(n, towards_light));
  fragment = vec4(colour.rgb * (0.45 + 0.55 * lambert), colour.a);
}
)";

GLuint compile(GLenum kind, const char* source, const char* name) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log - 1, nullptr, log);
    glDeleteShader(shader);
    throw RenderError(std::string("the ") + name + " shader does not compile: " + log);
  }
  return shader;
}

}  // namespace

unsigned link_program(const char* vertex_source, const char* fragment_source, const char* name) {
  const GLuint vertex = compile(GL_VERTEX_SHADER, vertex_source, "vertex");
  const GLuint fragment = compile(GL_FRAGMENT_SHADER, fragment_source, "fragment");
  const GLuint program = glCreateProgram();
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glLinkProgram(program);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(program, sizeof log - 1, nullptr, log);
    glDeleteProgram(program);
    throw RenderError(std::string("the ") + name + " program does not link: " + log);
  }
  return program;
}

ShadedProgram::ShadedProgram() {
  program_ = link_program(kVertexShader, kFragmentShader, "shading");
  mvp_ = glGetUniformLocation(program_, "mvp");
  normal_matrix_ = glGetUniformLocation(program_, "normal_matrix");
  colour_ = glGetUniformLocation(program_, "colour");
  light_ = glGetUniformLocation(program_, "towards_light");
}

ShadedProgram::~ShadedProgram() { glDeleteProgram(program_); }

void ShadedProgram::use() const { glUseProgram(program_); }

void ShadedProgram::set_light(const Eigen::Vector3d& l) const {
  glUniform3f(light_, static_cast<float>(l.x()), static_cast<float>(l.y()), static_cast<float>(l.z()));
}

void ShadedProgram::set_item(const std::array<float, 16>& mvp, const Eigen::Matrix3d& normal_matrix,
                             Rgba colour) const {
  glUniformMatrix4fv(mvp_, 1, GL_FALSE, mvp.data());
  float n[9];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) n[c * 3 + r] = static_cast<float>(normal_matrix(r, c));
  glUniformMatrix3fv(normal_matrix_, 1, GL_FALSE, n);
  glUniform4f(colour_, colour.r, colour.g, colour.b, colour.a);
}

}  // namespace wiper::render
