# tests of render/
