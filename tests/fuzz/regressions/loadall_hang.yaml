# Two disks meetingial: m}
, r: 0.5, material: m}
poreta_ese_springswo disks meeting head on; : {series_int.erval 050.0:, frame_interval: 0.01.5e5, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
elk_enmaterial: m}
, r: 0.5, material: m}
poreta_ese_springswo disks meeting head on; : bond}
