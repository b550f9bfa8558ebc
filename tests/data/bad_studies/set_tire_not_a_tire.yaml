suspensions:
  eccentric:
    template: eccentric
    set: {tire: /etc/passwd, damper.curve: /etc/hostname}
scenario: leyni
