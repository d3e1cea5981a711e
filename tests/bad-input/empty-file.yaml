# expect-exit: 1
# expect: tests/bad-input/empty-file.yaml: error: the file must be a mapping of keys to values; got nothing
