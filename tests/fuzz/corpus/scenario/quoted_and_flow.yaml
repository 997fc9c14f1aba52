#set output.write=[impacts]
#set description=
name: 'quoted.name_1'
description: "a \"quoted\" description: with colons, commas, # and unicode é"
plant: {kind: ball, backend: exact, restitution: 0.8}
controller: {name: deadbeat}
stop: {impacts: 50}
