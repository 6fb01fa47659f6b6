#0000
seed: 1
 de
budget:
 6-Dles00
seed: 1
!0000