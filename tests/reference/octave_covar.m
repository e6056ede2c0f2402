% Reference RMS values of the Eq. 24 quarter car on ISO 8608 roads, by GNU Octave's
% control package (covar). Run:  octave --no-gui --quiet octave_covar.m
% The system is built here from the equations of motion, independently of suspension_tf:
%   m1 zu'' = kt (zr - zu) - k (zu - zs) - c (zu' - zs')
%   m2 zs'' =                k (zu - zs) + c (zu' - zs')
% Road: ISO 8608, Gd(n0) at n0 = 0.1 cycles/m, speed v. White road velocity with intensity
% W = 2 pi^2 Gd n0^2 v (one-sided ISO level); filtered road zr' = -a zr + sqrt(W) w, a = 2 pi n00 v,
% w of unit intensity.
pkg load control
format long
cases = [ % m2 m1 kt k c Gd v n00
  3250 650 7.8e5 2.7e5 3.0e4 256e-6 20 0.011;
  400  45  2.0e5 2.0e4 1.5e3 64e-6  25 0.011;
  1200 150 5.0e5 6.0e4 3.0e3 1024e-6 10 0.02 ];
for i = 1:rows(cases)
  p = num2cell(cases(i,:)); [m2 m1 kt k c Gd v n00] = p{:};
  g = 9.80665; n0 = 0.1; W = 2*pi^2*Gd*n0^2*v; a = 2*pi*n00*v;
  % states x = [zr zu zs zu' zs'], input w (unit intensity)
  A = [ -a 0 0 0 0;
         0 0 0 1 0;
         0 0 0 0 1;
         kt/m1 -(kt+k)/m1 k/m1 -c/m1 c/m1;
         0 k/m2 -k/m2 c/m2 -c/m2 ];
  B = [sqrt(W); 0; 0; 0; 0];
  C = [ 0 k/m2 -k/m2 c/m2 -c/m2;          % body acceleration
        0 1 -1 0 0;                        % suspension deflection
        A(2,:) - A(3,:);                   % suspension velocity (zu' - zs')
        1 -1 0 0 0;                        % tire deflection
        kt/((m1+m2)*g) -kt/((m1+m2)*g) 0 0 0 ]; % relative dynamic load
  Pf = covar(ss(A, B, C, zeros(5,1)), 1);
  % white road velocity: states [z1 z2 zu' zs'], z1 = zr - zu, input zr'
  Aw = [ 0 0 -1 0; 0 0 1 -1; kt/m1 -k/m1 -c/m1 c/m1; 0 k/m2 c/m2 -c/m2 ];
  Bw = [1; 0; 0; 0];
  Cw = [ 0 k/m2 c/m2 -c/m2; 0 1 0 0; 0 0 1 -1; 1 0 0 0; kt/((m1+m2)*g) 0 0 0 ];
  Pw = covar(ss(Aw, Bw, Cw, zeros(5,1)), W);
  printf("filtered %d: %s\n", i, sprintf("%.15e ", sqrt(diag(Pf))));
  printf("white    %d: %s\n", i, sprintf("%.15e ", sqrt(diag(Pw))));
end
