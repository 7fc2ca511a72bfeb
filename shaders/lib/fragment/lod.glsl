// The level of detail GL computes for a lookup here (lambda, relative to the base level).
float sg_query_lod(sampler2D s, vec2 uv) { return textureQueryLod(s, uv).y; }
