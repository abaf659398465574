# owned by the tools test suite
