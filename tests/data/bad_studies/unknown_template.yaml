suspensions:
  reference: {template: reference}
  novel: {template: eccentirc}
scenario: leyni
