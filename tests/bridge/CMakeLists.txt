# tests for bridge: see below
