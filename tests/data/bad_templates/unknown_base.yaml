extends: eccentirc
