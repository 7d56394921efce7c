// Fixture for tools/check-slots.sh: a literal binding in a pass shader.
layout(binding = 2) uniform sampler2D uInput;
