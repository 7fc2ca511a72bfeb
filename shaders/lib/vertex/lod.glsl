// Vertex lookups always read the base level.
float sg_query_lod(sampler2D s, vec2 uv) { return 0.0; }
