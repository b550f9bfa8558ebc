suspensions: [reference]
scenario: random_road_b
outputs: {spectra: 3}
