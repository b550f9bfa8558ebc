kind: monoshock
